// Cost of the paper's high-alpha manoeuvre (req~sim1~1, 30 s, issue 8's aim: <= 30 ms on one
// core): the whole run as `andi run sim1` flies it (with and without adaptation), and the cost
// of one 10 ms control frame split into its parts. The controller is not instrumented: sim1 is
// flown once by a recorder loop of the same public calls as run_f15 (checked against run_f15's
// log, sample by sample), every frame's inputs are kept, and each part is replayed on them
// through the public functions that F15Controller::step calls (dsn~f15-frame-order~1):
//   plant      the truth over one frame: the RK4 substeps and the evaluation at the frame's end;
//   inversion  the onboard model about the estimated positions (eq56-eq60), the schedules
//              (eq65), T_a (eq64), eq68 with held axes, eq63 and the nozzle priority (fig3);
//   nn         the input vector mu from the delayed history, and for the three channels the
//              network output (eq10), the training signal and the weight update (eq13);
//   rest       stage states (eq50, eq53), innovation, pseudocontrol (eq27), actuator estimate
//              and hedge (fig7, eq70), reference models and observer (eq33);
//   logging    what run_f15 adds per frame for the log: the truth's y^(r) by a central
//              difference along the flow (three plant evaluations), Delta, and the CSV row.
// Per-frame figures are in the counter "per_frame" (seconds per frame, averaged over the 3001
// frames of sim1). Run:
//   build/release/tests/benchmarks/andi_benchmarks --benchmark_filter='Sim1|Frame'
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "andi/aircraft/f15_controller_inputs.hpp"
#include "andi/aircraft/f15_plant.hpp"
#include "andi/aircraft/f15_trim.hpp"
#include "andi/design/control_law.hpp"
#include "andi/design/reference_model.hpp"
#include "andi/flightcontrol/actuator_estimator.hpp"
#include "andi/flightcontrol/f15_controller.hpp"
#include "andi/flightcontrol/thrust_vector_scheduling.hpp"
#include "andi/ndi/plant.hpp"
#include "andi/nn/weight_laws.hpp"
#include "andi/sim/f15_run.hpp"

namespace {

using namespace andi;
namespace f15 = aircraft::f15;
namespace fc = flightcontrol;

// The inputs of one frame, as the controller and the plant saw them.
struct RecordedFrame {
  Eigen::VectorXd x;                                         // plant state at t_k
  fc::Measurements m;                                        // ideal measurements at t_k
  fc::F15Commands y_c;                                       // commands at t_k
  fc::F15Frame f;                                            // the controller's signals of frame k
  fc::EffectorVector u2_hat_previous, u2_hat_rate_previous;  // estimator state entering frame k
  Eigen::Vector3d u_e_previous;                              // effective control of frame k-1
};

struct Recording {
  f15::PlantConfig plant;
  fc::F15ControllerConfig controller;
  std::unique_ptr<fc::F15Controller> controller_instance;  // the recorder's controller: its design, gains, observer
  std::vector<RecordedFrame> frames;
  fc::Measurements trim_measurements;
  fc::EffectorVector trim_effectors;
  int substeps = 0;
};

// The controller configuration run_f15 builds for an options record.

// Flies sim1 (adaptive, RSS, TVC) with the calls of run_f15 and keeps every frame's inputs;
// throws when the recorded alpha differs from run_f15's log, so the replay is of the real run.
Recording record_sim1() {
  const sim::F15RunOptions o;  // sim1 as `andi run sim1` flies it
  Recording r;
  const f15::TrimPoint trim = f15::trim_wings_level(f15::PlantConfig{});
  r.plant = trim.config;
  r.controller = sim::f15_controller_config(o, r.plant);
  r.substeps = o.plant_substeps;
  r.trim_effectors = fc::effector_vector(trim.command);
  const double T = r.controller.frame_s, h = T / o.plant_substeps;
  Eigen::VectorXd x = trim.state;
  f15::PlantEvaluation e = f15::evaluate_plant(r.plant, x, trim.command);
  r.trim_measurements = f15::ideal_measurements(r.plant, e);
  r.controller_instance = std::make_unique<fc::F15Controller>(r.controller, r.trim_measurements, r.trim_effectors);
  fc::F15Controller& controller = *r.controller_instance;
  fc::EffectorVector u2_prev = fc::initial_actuator_estimate(r.trim_effectors, r.controller.estimator),
                     rate_prev = fc::EffectorVector::Zero();
  Eigen::Vector3d u_e_prev(r.trim_effectors[fc::effector::aileron], r.trim_effectors[fc::effector::stabilator],
                           r.trim_effectors[fc::effector::rudder]);
  const long long frames = std::llround(o.sim1.duration_s / T);
  for (long long k = 0; k <= frames; ++k) {
    RecordedFrame rf;
    rf.x = x;
    rf.m = f15::ideal_measurements(r.plant, e);
    rf.y_c = sim::sim1_commands(o.sim1, static_cast<double>(k) * T);
    rf.u2_hat_previous = u2_prev;
    rf.u2_hat_rate_previous = rate_prev;
    rf.u_e_previous = u_e_prev;
    rf.f = controller.step(rf.m, rf.y_c);
    rate_prev = (rf.f.u2_hat - u2_prev) / T;
    u2_prev = rf.f.u2_hat;
    u_e_prev = rf.f.u_e;
    const f15::Effectors command = fc::effectors_from_vector(rf.f.commands);
    r.frames.push_back(std::move(rf));
    if (k == frames) break;
    for (int j = 0; j < o.plant_substeps; ++j) x = f15::plant_step(r.plant, x, command, h);
    e = f15::evaluate_plant(r.plant, x, command);
  }
  const sim::F15Run check = sim::run_f15(o);
  const std::size_t alpha = check.log.column("alpha_deg");
  if (check.log.rows() != r.frames.size()) throw std::runtime_error("recorder: frame count differs from run_f15");
  for (std::size_t k = 0; k < r.frames.size(); ++k) {
    if (check.log.at(k, alpha) != aircraft::units::deg_from_rad(r.frames[k].m.alpha_rad)) {
      throw std::runtime_error("recorder: alpha differs from run_f15 at frame " + std::to_string(k));
    }
  }
  return r;
}

const Recording& sim1_recording() {
  static const Recording r = record_sim1();
  return r;
}

void set_per_frame(benchmark::State& state, std::size_t frames) {
  state.counters["per_frame"] = benchmark::Counter(
      static_cast<double>(frames), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The whole run as `andi run sim1 [--no-adaptation]` flies it (with the log and the summary).
void BM_Sim1Run(benchmark::State& state) {
  sim::F15RunOptions o;
  o.adaptation = state.range(0) != 0;
  for (auto _ : state) {
    sim::F15Run run = sim::run_f15(o);
    benchmark::DoNotOptimize(run.summary.alpha_max_deg);
  }
  state.counters["run_s"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["sim_to_wall"] = benchmark::Counter(o.sim1.duration_s, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(o.adaptation ? "sim1, 30 s, NN/PCH" : "sim1, 30 s, no adaptation");
}
BENCHMARK(BM_Sim1Run)->ArgName("adaptation")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// The plant over one frame: the RK4 substeps under the held command and the evaluation at the
// frame's end that gives the next measurements.
void BM_FramePlant(benchmark::State& state) {
  const Recording& r = sim1_recording();
  const double h = r.controller.frame_s / r.substeps;
  for (auto _ : state) {
    for (const RecordedFrame& rf : r.frames) {
      const f15::Effectors command = fc::effectors_from_vector(rf.f.commands);
      Eigen::VectorXd x = rf.x;
      for (int j = 0; j < r.substeps; ++j) x = f15::plant_step(r.plant, x, command, h);
      const f15::PlantEvaluation e = f15::evaluate_plant(r.plant, x, command);
      benchmark::DoNotOptimize(e.outputs.alpha_rad);
    }
  }
  set_per_frame(state, r.frames.size());
  state.SetLabel("RK4 x" + std::to_string(r.substeps) + " + evaluation, per frame");
}
BENCHMARK(BM_FramePlant)->Unit(benchmark::kMillisecond);

// Inversion and allocation: steps (4) and (5) of dsn~f15-frame-order~1.
void BM_FrameInversionAllocation(benchmark::State& state) {
  const Recording& r = sim1_recording();
  const fc::OnboardModelConfig& onboard = r.controller.onboard;
  for (auto _ : state) {
    for (const RecordedFrame& rf : r.frames) {
      const fc::InversionModel model = fc::inversion_model(onboard, rf.m, rf.u2_hat_previous, rf.u2_hat_rate_previous);
      const fc::ThrustVectorSchedules schedules =
          fc::thrust_vector_schedules(fc::moment_margins(model.B, fc::EffectorVector::Zero()));
      const fc::AllocationMatrix T_a = fc::allocation_matrix(schedules);
      const fc::HeldAxisControl solved = fc::effective_control_holding_unusable_axes(rf.f.nu, model.F, model.G, model.A,
                                                                                     model.B, T_a, rf.u_e_previous);
      const fc::EffectorVector commands = fc::nozzle_limited_commands(fc::allocated_effector_commands(T_a, solved.u_e));
      benchmark::DoNotOptimize(commands.data());
    }
  }
  set_per_frame(state, r.frames.size());
  state.SetLabel("onboard model, schedules, T_a, eq68, nozzle priority, per frame");
}
BENCHMARK(BM_FrameInversionAllocation)->Unit(benchmark::kMillisecond);

// The adaptive element: mu, and per channel the output and the weight update (steps (2), (7)).
// The weights are the initial guesses of each channel (the step does not expose the adapted
// ones); the cost of the dense products and sigmoids does not depend on their values.
void BM_FrameNn(benchmark::State& state) {
  const Recording& r = sim1_recording();
  const fc::F15ControllerConfig& c = r.controller;
  const design::LinearDesign& d = r.controller_instance->design();
  std::array<nn::AdaptiveElement, 3> networks;
  for (int i = 0; i < 3; ++i) {
    networks[static_cast<std::size_t>(i)] = fc::channel_network(
        c.table1, i, c.seed + static_cast<std::uint64_t>(i), c.seed + 1000 + static_cast<std::uint64_t>(i), c.v0_scale);
  }
  const double g = c.onboard.gravity_m_s2;
  for (auto _ : state) {
    nn::InputHistory history(
        fc::f15_input_layout(c.table1.delay_s),
        fc::nn_measurements(r.trim_measurements, fc::stage_states(r.trim_measurements, g)).vector(),
        r.frames.front().u_e_previous);
    std::array<nn::ShlWeights, 3> weights{networks[0].initial, networks[1].initial, networks[2].initial};
    // The controller's in-place forms, with storage kept from frame to frame (dsn~frame-no-heap~1).
    Eigen::VectorXd mu;
    nn::TrainingSignal training;
    Eigen::RowVectorXd r_i;
    std::array<nn::NetworkEvaluation, 3> at;
    std::array<nn::WeightLawWorkspace, 3> workspaces;
    std::array<nn::WeightRates, 3> rates;
    for (const RecordedFrame& rf : r.frames) {
      const Eigen::Matrix<double, 7, 1> now = fc::nn_measurements(rf.m, fc::stage_states(rf.m, g)).vector();
      history.assemble_into(now, mu);
      nn::training_signal_into(rf.f.E_hat, d.P, d.B, training);
      for (std::size_t i = 0; i < 3; ++i) {
        nn::evaluate_into(networks[i].activation_potentials, weights[i], mu, at[i]);
        benchmark::DoNotOptimize(at[i].nu_ad.data());
        r_i = training.r.segment(static_cast<Eigen::Index>(i), 1);
        nn::weight_rates_into(mu, at[i], r_i, weights[i], networks[i].initial, networks[i].gains, workspaces[i],
                              rates[i]);
        nn::euler_step_in_place(weights[i], rates[i], c.frame_s);
      }
      history.push(now, rf.f.u_e);
    }
  }
  set_per_frame(state, r.frames.size());
  state.SetLabel("mu, 3 x (output, eq13 update), per frame");
}
BENCHMARK(BM_FrameNn)->Unit(benchmark::kMillisecond);

// The rest of the controller frame: steps (1), (3), (6) and the reference-model and observer
// updates of (7). (The input history's push is counted in BM_FrameNn.)
void BM_FrameRest(benchmark::State& state) {
  const Recording& r = sim1_recording();
  const fc::F15ControllerConfig& c = r.controller;
  const design::LinearDesign& d = r.controller_instance->design();
  for (auto _ : state) {
    for (const RecordedFrame& rf : r.frames) {
      fc::require_usable(rf.m);
      const fc::StageStates s = fc::stage_states(rf.m, c.onboard.gravity_m_s2);
      const Eigen::Vector3d y(s.p_s_rad_s, rf.m.alpha_rad, rf.m.beta_rad);
      const Eigen::VectorXd z = design::measured_error(d.reference.r, rf.f.y_M, y);
      const design::Pseudocontrol pc =
          design::pseudocontrol(d.gains, rf.f.E_hat, rf.f.y_M, rf.y_c.vector(), rf.f.nu_ad);
      const fc::EffectorVector u2_hat =
          fc::limited_actuator_estimate(rf.u2_hat_previous, rf.f.allocated, c.frame_s, c.estimator).u2;
      const fc::InversionModel& model = rf.f.model;
      const Eigen::Vector3d nu_h =
          fc::hedge_signal(pc.nu, fc::achieved_pseudocontrol(model.F, model.G, model.A, model.B, u2_hat));
      const Eigen::VectorXd y_M = design::reference_model_step(d.reference, rf.f.y_M, rf.y_c.vector(), nu_h, c.frame_s);
      const Eigen::VectorXd E_hat = design::observer_frame(d, rf.f.E_hat, z);
      benchmark::DoNotOptimize(y_M.data());
      benchmark::DoNotOptimize(E_hat.data());
    }
  }
  set_per_frame(state, r.frames.size());
  state.SetLabel("stage states, pseudocontrol, estimator, hedge, reference models, observer, per frame");
}
BENCHMARK(BM_FrameRest)->Unit(benchmark::kMillisecond);

// What run_f15 adds per frame for its log: y^(r) of the truth by the central difference along
// the flow (dsn~fig13-true-inversion-error~1), Delta, and a CSV row of the log's width.
void BM_FrameLogging(benchmark::State& state) {
  const Recording& r = sim1_recording();
  const double tau = sim::F15RunOptions{}.derivative_step_s;
  const std::size_t width = sim::run_f15([] {
                              sim::F15RunOptions o;
                              o.duration_s = 0.01;
                              return o;
                            }())
                                .log.columns()
                                .size();
  for (auto _ : state) {
    sim::CsvLog log(std::vector<std::string>(width, "c"));
    for (const RecordedFrame& rf : r.frames) {
      const f15::Effectors command = fc::effectors_from_vector(rf.f.commands);
      const Eigen::VectorXd f_x = f15::plant_derivative(r.plant, rf.x, command);
      const Eigen::VectorXd y1_dot = ndi::derivative_along(
          [&](const Eigen::VectorXd& z) {
            const f15::PlantOutputs o = f15::evaluate_plant(r.plant, z, command).outputs;
            return Eigen::VectorXd(Eigen::Vector3d(o.p_s_rad_s, o.alpha_dot_rad_s, o.beta_dot_rad_s));
          },
          rf.x, f_x, tau);
      const fc::InversionModel& model = rf.f.model;
      const Eigen::Vector3d Delta =
          y1_dot - fc::achieved_pseudocontrol(model.F, model.G, model.A, model.B, rf.f.u2_hat);
      std::vector<double> row(width, Delta(1));
      row[0] = static_cast<double>(log.rows());
      log.add_row(row);
    }
    benchmark::DoNotOptimize(log.rows());
  }
  set_per_frame(state, r.frames.size());
  state.SetLabel("truth y^(r) (3 plant evaluations), Delta, CSV row, per frame");
}
BENCHMARK(BM_FrameLogging)->Unit(benchmark::kMillisecond);

}  // namespace
