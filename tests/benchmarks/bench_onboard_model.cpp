// Cost of the F-15 controller's onboard model per control frame: F-hat, G-hat, A-hat, B-hat of
// eq56-eq60 at a rolling, sideslipping state (35 evaluations of the baseline loads for the
// partial derivatives), and the two stage inversions of eq52 in the paper's step-by-step form
// (paper_form::stage_one_controls, paper_form::conventional_effective_control; not flown: the
// controller's one-solve eq68 is in bench_allocation.cpp).
#include <benchmark/benchmark.h>

#include "andi/flightcontrol/stage_inversion.hpp"
#include "andi/flightcontrol/paper_forms.hpp"
#include "flightcontrol/plant_cases.hpp"

namespace {

using namespace andi::flightcontrol;
namespace f15 = andi::aircraft::f15;
using andi::aircraft::f15::onboard_config_for;

struct Frame {
  OnboardModelConfig config;
  Measurements measurements;
  EffectorVector positions;
  EffectorVector rates;
};

const Frame& frame() {
  static const Frame f = [] {
    const f15::PlantConfig c = andi::testing::baseline_plant_config();
    const Eigen::VectorXd x = andi::testing::perturbed_state(1.0, 20.0);
    const f15::PlantEvaluation e = f15::evaluate_plant(c, x, andi::testing::moving_command(x));
    return Frame{onboard_config_for(c), andi::testing::ideal_measurements(c, e),
                 andi::testing::effector_positions_of(x), andi::testing::effector_rates_of(e.derivative)};
  }();
  return f;
}

void BM_InversionModel(benchmark::State& state) {
  const Frame& f = frame();
  for (auto _ : state) {
    InversionModel m = inversion_model(f.config, f.measurements, f.positions, f.rates);
    benchmark::DoNotOptimize(m.B.data());
  }
  state.SetLabel("F, G, A, B of one frame");
}
BENCHMARK(BM_InversionModel);

void BM_StageInversions(benchmark::State& state) {
  const Frame& f = frame();
  const InversionModel m = inversion_model(f.config, f.measurements, f.positions, f.rates);
  const Eigen::Vector3d nu(0.4, -1.2, 0.3);
  for (auto _ : state) {
    Eigen::Vector3d ue =
        paper_form::conventional_effective_control(m, paper_form::stage_one_controls(m, nu, 1e-6), 1e-9);
    benchmark::DoNotOptimize(ue.data());
  }
  state.SetLabel("paper form (not flown): u1 (eq50) and u_e (eq57) by eq52");
}
BENCHMARK(BM_StageInversions);

}  // namespace
