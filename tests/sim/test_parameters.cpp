#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "andi/sim/parameters.hpp"

namespace sim = andi::sim;

// [utest->dsn~sweep-parameters~1]
TEST_CASE("run parameters: each name is unique, its default lies in its range, and set then get is the identity") {
  const sim::F15RunOptions defaults;
  std::set<std::string> names;
  for (const sim::RunParameter& p : sim::f15_run_parameters()) {
    INFO(p.name);
    CHECK(names.insert(p.name).second);
    CHECK_FALSE(p.unit.empty());
    const double d = p.get(defaults);
    CHECK((p.low_open ? d > p.low : d >= p.low));
    CHECK(d <= p.high);
    sim::F15RunOptions o;
    const double v = p.whole ? p.high : 0.5 * (p.low + p.high);
    sim::set_run_parameter(o, p.name, v);
    CHECK(p.get(o) == v);
    // Only that parameter moved.
    const auto changed = sim::changed_run_parameters(o, defaults);
    CHECK(changed.size() == (v == d ? 0u : 1u));
  }
}

// [utest->dsn~sweep-parameters~1]
TEST_CASE("run parameters: values outside the range, fractions of whole ones and unknown names are refused") {
  sim::F15RunOptions o;
  CHECK_THROWS_WITH(sim::set_run_parameter(o, "controller.roll_q", 0.0), Catch::Contains("is not in (0, 1000]"));
  CHECK_THROWS_WITH(sim::set_run_parameter(o, "controller.roll_q", NAN), Catch::Contains("controller.roll_q"));
  CHECK_THROWS_WITH(sim::set_run_parameter(o, "controller.hedge", 0.5), Catch::Contains("a whole number in [0, 1]"));
  CHECK_THROWS_WITH(sim::set_run_parameter(o, "truth.damping_scale", -0.1), Catch::Contains("[0, 10]"));
  CHECK_THROWS_WITH(sim::f15_run_parameter("controller.roll"), Catch::Contains("known: adaptation"));
  CHECK(o.controller.roll_lyapunov_weight == sim::F15RunOptions{}.controller.roll_lyapunov_weight);
}

// [utest->dsn~sweep-parameters~1]
TEST_CASE("run parameters: name=value is parsed exactly and numbers are written back in their shortest form") {
  const auto [name, value] = sim::parse_parameter_assignment("controller.roll_q=3.3333333333333335");
  CHECK(name == "controller.roll_q");
  CHECK(value == 1.0 / 0.3);
  CHECK(sim::shortest_number(1.0 / 0.3) == "3.3333333333333335");
  CHECK(sim::shortest_number(0.1) == "0.1");
  CHECK(sim::shortest_number(20.0) == "20");
  CHECK_THROWS_WITH(sim::parse_parameter_assignment("roll_q"), Catch::Contains("is not name=value"));
  CHECK_THROWS_WITH(sim::parse_parameter_assignment("roll_q=3x"), Catch::Contains("not a finite number"));
  CHECK_THROWS_WITH(sim::parse_parameter_assignment("roll_q=inf"), Catch::Contains("not a finite number"));
  // Degrees at the edge: the doublet is stored in rad/s.
  sim::F15RunOptions o;
  sim::set_run_parameter(o, "sim1.doublet_rate_deg_s", 3.0);
  CHECK(o.sim1.doublet_rad_s == Approx(3.0 * M_PI / 180.0).epsilon(1e-15));
}

// [utest->dsn~f15-calibration-protocol~1]
TEST_CASE("named configurations: first-choices restores the open choices before the calibration") {
  sim::F15RunOptions o;
  const sim::F15RunOptions calibrated;
  sim::apply_named_configuration(o, "calibrated");
  CHECK(sim::changed_run_parameters(o, calibrated).empty());
  sim::apply_named_configuration(o, "first-choices");
  CHECK(o.controller.roll_lyapunov_weight == 1.0 / 0.3);
  CHECK(o.controller.observer_speed == 40.0);
  CHECK(o.controller.v0_scale == 0.5);
  CHECK(sim::changed_run_parameters(o, calibrated).size() == 3);
  // The calibrated point of the protocol's sweep (spec/sweeps/calibration.json, case 323).
  CHECK(calibrated.controller.roll_lyapunov_weight == 37.03703703703704);
  CHECK(calibrated.controller.observer_speed == 60.0);
  CHECK(calibrated.controller.v0_scale == 0.0);
  CHECK(calibrated.controller.diagnostics.nn_control_quotient_scale == 1.0);
  CHECK_THROWS_WITH(sim::apply_named_configuration(o, "tuned"), Catch::Contains("known: calibrated, first-choices"));
}
