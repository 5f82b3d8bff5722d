// Cost of the allocation part of one control frame (Section V.C.2-V.C.4), on a fixed generated
// frame. BM_FlightAllocation is what F15Controller::step flies at its stage (5): the margins at
// centred effectors and the scheduling values (eq65, dsn~eq65-moment-margins~1), T_a (eq64), eq68
// with unusable axes held (effective_control_holding_unusable_axes), u1, eq63 and the nozzle
// priority (fig3). BM_PaperFormInvertAndAllocate is the paper's fig5 chain
// (paper_form::invert_and_allocate, which the flight path does not call), kept for comparison.
#include <benchmark/benchmark.h>

#include "andi/flightcontrol/allocation.hpp"
#include "andi/flightcontrol/effective_control.hpp"
#include "andi/flightcontrol/paper_forms.hpp"
#include "andi/flightcontrol/thrust_vector_scheduling.hpp"
#include "flightcontrol/allocation_cases.hpp"

namespace {

using namespace andi::flightcontrol;

struct AllocationFrame {
  Eigen::Matrix3d G;
  EffectivenessMatrix B;
  Eigen::Vector3d nu, F, A;
};

AllocationFrame allocation_frame() {
  andi::nn::SeededUniform draw(20080101);
  AllocationFrame f;
  f.G = andi::testing::draw_stage1_gain(draw);
  f.B = andi::testing::draw_effectiveness(draw);
  f.nu = andi::testing::draw_vector(draw, 10.0);
  f.F = andi::testing::draw_vector(draw, 10.0);
  f.A = andi::testing::draw_vector(draw, 10.0);
  return f;
}

void BM_FlightAllocation(benchmark::State& state) {
  const AllocationFrame f = allocation_frame();
  const Eigen::Vector3d u_e_previous = Eigen::Vector3d::Zero();
  for (auto _ : state) {
    const AllocationMatrix T_a =
        allocation_matrix(thrust_vector_schedules(moment_margins(f.B, EffectorVector::Zero())));
    const HeldAxisControl solved = effective_control_holding_unusable_axes(f.nu, f.F, f.G, f.A, f.B, T_a, u_e_previous);
    const Eigen::Vector3d u1 = f.A + f.B * (T_a * solved.u_e);
    const EffectorVector commands = nozzle_limited_commands(allocated_effector_commands(T_a, solved.u_e));
    benchmark::DoNotOptimize(u1.data());
    benchmark::DoNotOptimize(commands.data());
  }
  state.SetLabel("what flies: margins at centred effectors, S, T_a, eq68 with held axes, u1, eq63, fig3");
}
BENCHMARK(BM_FlightAllocation);

void BM_PaperFormInvertAndAllocate(benchmark::State& state) {
  const AllocationFrame f = allocation_frame();
  EffectorVector estimated = EffectorVector::Zero();
  estimated[effector::aileron] = 0.1;  // partly used travel, so every margin branch runs
  estimated[effector::nozzle_pitch_left] = 0.2;
  for (auto _ : state) {
    const AllocationMatrix T_a = allocation_matrix(thrust_vector_schedules(moment_margins(f.B, estimated)));
    const paper_form::InvertedAndAllocated out = paper_form::invert_and_allocate(f.nu, f.F, f.G, f.A, f.B, T_a);
    benchmark::DoNotOptimize(out.commands.data());
  }
  state.SetLabel("paper form (not flown): margins, S, T_a, checked eq68 solve, eq63, fig3");
}
BENCHMARK(BM_PaperFormInvertAndAllocate);

}  // namespace
