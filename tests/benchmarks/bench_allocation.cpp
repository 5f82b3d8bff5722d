// Cost of the allocation part of one control frame (Section V.C.2-V.C.4): the margins and
// scheduling values (eq65), T_a (eq64), and the checked combined inversion with allocation and
// nozzle limit (eq68, eq63, fig3: invert_and_allocate), on a fixed generated frame.
#include <benchmark/benchmark.h>

#include "andi/flightcontrol/allocation.hpp"
#include "andi/flightcontrol/effective_control.hpp"
#include "andi/flightcontrol/thrust_vector_scheduling.hpp"
#include "flightcontrol/allocation_cases.hpp"

namespace {

using namespace andi::flightcontrol;

void BM_ScheduleAllocateInvert(benchmark::State& state) {
  andi::nn::SeededUniform draw(20080101);
  const Eigen::Matrix3d G = andi::testing::draw_stage1_gain(draw);
  const EffectivenessMatrix B = andi::testing::draw_effectiveness(draw);
  const Eigen::Vector3d nu = andi::testing::draw_vector(draw, 10.0), F = andi::testing::draw_vector(draw, 10.0),
                        A = andi::testing::draw_vector(draw, 10.0);
  EffectorVector estimated = EffectorVector::Zero();
  estimated[effector::aileron] = 0.1;  // partly used travel, so every margin branch runs
  estimated[effector::nozzle_pitch_left] = 0.2;
  for (auto _ : state) {
    const AllocationMatrix T_a = allocation_matrix(thrust_vector_schedules(moment_margins(B, estimated)));
    const InvertedAndAllocated out = invert_and_allocate(nu, F, G, A, B, T_a);
    benchmark::DoNotOptimize(out.commands.data());
  }
  state.SetLabel("margins, S, T_a, checked eq68 solve, eq63, fig3");
}
BENCHMARK(BM_ScheduleAllocateInvert);

}  // namespace
