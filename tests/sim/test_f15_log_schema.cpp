#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

#include "andi/aircraft/units.hpp"
#include "andi/sim/f15_log_schema.hpp"
#include "andi/sim/f15_run.hpp"

using namespace andi;

namespace {

// A frame with a distinct value in every signal the checks read, so that a column reading its
// neighbour's signal shows.
struct HandMadeF15Frame {
  flightcontrol::F15Commands y_c{0.01, 0.02, 0.03};
  aircraft::f15::PlantEvaluation truth;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(aircraft::f15::plant_index::size);
  flightcontrol::F15Frame frame;
  Eigen::Vector3d Delta{0.4, 0.5, 0.6};
  Eigen::Vector3d Delta_seen{0.7, 0.8, 0.9};
  sim::F15ErrorVector E_tilde{2.0, 3.0, 4.0, 5.0, 6.0};
  HandMadeF15Frame() {
    truth.outputs.alpha_rad = 0.3;
    truth.outputs.beta_rad = -0.05;
    truth.outputs.effectors.rudder_rad = 0.11;
    x(aircraft::f15::plant_index::x_alpha) = 14.0;
    frame.y_M = (Eigen::VectorXd(5) << 0.1, 0.2, 0.3, 0.4, 0.5).finished();
    frame.E_hat = Eigen::VectorXd::Zero(5);
    frame.nu = Eigen::Vector3d(1.0, 2.0, 3.0);
    frame.nu_ad = Eigen::Vector3d(4.0, 5.0, 6.0);
    frame.nu_h = Eigen::Vector3d(7.0, 8.0, 9.0);
    frame.commands = flightcontrol::EffectorVector::LinSpaced(8, 0.01, 0.08);
    frame.limited[flightcontrol::effector::rudder] = true;
  }
  sim::F15FrameRecord record(double t_s, long long excursions) const {
    return {t_s, y_c, truth, x, frame, Delta, Delta_seen, E_tilde, excursions};
  }
};

double value_of(const std::vector<std::string>& names, const std::vector<double>& row, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return row.at(i);
  }
  FAIL("no column " << name);
  return 0.0;
}

}  // namespace

// [utest->req~sim-setup~1]
TEST_CASE("F-15 log schema: run_f15's header is the schema's names in order, each name once", "[sim][f15][log]") {
  const sim::LogSchema<sim::F15FrameRecord> schema = sim::f15_log_schema();
  sim::F15RunOptions o;
  o.duration_s = 0.01;
  const sim::F15Run run = sim::run_f15(o);
  CHECK(run.log.columns() == schema.names());
  CHECK(run.log.rows() == 2);
  // 20 signals, 2 x 8 effector positions, 5 x 3 channels, 5 Etilde, 2 x 3 weight norms, 3
  // schedules, the excursion count and 8 limit flags.
  CHECK(schema.size() == 20 + 16 + 15 + 5 + 6 + 3 + 1 + 8);
  CHECK(std::set<std::string>(schema.names().begin(), schema.names().end()).size() == schema.size());
  CHECK(schema.names().front() == "t_s");  // the time names a non-finite value (CsvLog)
}

TEST_CASE("F-15 log schema: a column's value is its expression of the frame record", "[sim][f15][log]") {
  using aircraft::units::deg_from_rad;
  namespace fc = flightcontrol;
  const sim::LogSchema<sim::F15FrameRecord> schema = sim::f15_log_schema();
  const HandMadeF15Frame h;
  std::vector<double> row(schema.size());
  schema.fill(h.record(2.5, 7), row);
  const std::vector<std::string>& n = schema.names();
  CHECK(value_of(n, row, "t_s") == 2.5);
  // The truth, converted to degrees.
  CHECK(value_of(n, row, "alpha_deg") == deg_from_rad(0.3));
  CHECK(value_of(n, row, "beta_deg") == deg_from_rad(-0.05));
  CHECK(value_of(n, row, "alpha_M_deg") == deg_from_rad(0.2));
  CHECK(value_of(n, row, "beta_M_deg") == deg_from_rad(0.4));
  CHECK(value_of(n, row, "x_alpha_rad_s") == 14.0);
  // The effector groups: the command and the achieved position of the same effector.
  CHECK(value_of(n, row, "delta_r_cmd_deg") == deg_from_rad(h.frame.commands(fc::effector::rudder)));
  CHECK(value_of(n, row, "delta_r_deg") == deg_from_rad(0.11));
  CHECK(value_of(n, row, "delta_e_deg") == 0.0);
  // The channel groups.
  CHECK(value_of(n, row, "nu_ad_beta_rad_s2") == 6.0);
  CHECK(value_of(n, row, "Delta_alpha_rad_s2") == 0.5);
  CHECK(value_of(n, row, "Delta_seen_p_s_rad_s2") == 0.7);
  CHECK(value_of(n, row, "nu_h_p_s_rad_s2") == 7.0);
  CHECK(value_of(n, row, "Etilde_beta_dot_rad_s") == 6.0);
  CHECK(value_of(n, row, "aero_excursions") == 7.0);
  CHECK(value_of(n, row, "delta_r_limited") == 1.0);
  CHECK(value_of(n, row, "delta_a_limited") == 0.0);
}
