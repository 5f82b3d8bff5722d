// Heap allocations of the F-15 control frame and of the plant step (dsn~frame-no-heap~1),
// counted by the process-wide counting allocator of tests/support/counting_malloc.cpp. This file
// is the whole of the andi_heap_tests binary (tests/sim/CMakeLists.txt): the allocator would
// count Catch2's and every other test's allocations in andi_tests.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "andi/aircraft/f15_controller_inputs.hpp"
#include "andi/aircraft/f15_plant.hpp"
#include "andi/aircraft/f15_trim.hpp"
#include "andi/flightcontrol/f15_controller.hpp"
#include "andi/sim/f15_run.hpp"
#include "support/counting_malloc.hpp"

namespace {

using namespace andi;
namespace f15 = aircraft::f15;
namespace fc = flightcontrol;
using testing::HeapAllocationCount;

// The largest count of one frame's part over the counted frames, and their sum.
struct PartCount {
  std::uint64_t max_per_frame = 0;
  std::uint64_t total = 0;
  void add(std::uint64_t n) {
    max_per_frame = std::max(max_per_frame, n);
    total += n;
  }
};

struct FrameHeapCounts {
  PartCount controller;  // F15Controller::step
  PartCount plant;       // the plant's RK4 substeps over the frame and the evaluation at its end
  long long frames = 0;
};

// Flies a scenario with the calls of run_f15 (the same trim, controller configuration, plant
// substeps and frame-end evaluation) and counts the allocations of the controller frame and of
// the plant over the frame, after `warm_up` frames.
FrameHeapCounts count_frames(const sim::F15RunOptions& o, long long warm_up) {
  const f15::TrimPoint trim = f15::trim_wings_level(f15::PlantConfig{});
  const f15::PlantConfig plant = trim.config;
  const fc::F15ControllerConfig cc = sim::f15_controller_config(o, plant);
  const double T = cc.frame_s, h = T / o.plant_substeps;
  Eigen::VectorXd x = trim.state;
  f15::PlantEvaluation e = f15::evaluate_plant(plant, x, trim.command);
  fc::F15Controller controller(cc, f15::ideal_measurements(plant, e), fc::effector_vector(trim.command));
  const double duration = o.scenario == sim::F15Case::sim1 ? o.sim1.duration_s : o.sim2.duration_s;
  const long long frames = std::llround(duration / T);
  FrameHeapCounts counts;
  fc::F15Frame f;
  for (long long k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) * T;
    const fc::Measurements m = f15::ideal_measurements(plant, e);
    const fc::F15Commands y_c = o.scenario == sim::F15Case::sim1 ? sim::sim1_commands(o.sim1, t)
                                                                 : sim::sim2_commands(o.sim2, t, trim.alpha_rad);
    const HeapAllocationCount in_controller;
    f = controller.step(m, y_c);
    const std::uint64_t controller_count = in_controller.count();
    const f15::Effectors command = fc::effectors_from_vector(f.commands);
    const HeapAllocationCount in_plant;
    for (int j = 0; j < o.plant_substeps; ++j) x = f15::plant_step(plant, x, command, h);
    e = f15::evaluate_plant(plant, x, command);
    const std::uint64_t plant_count = in_plant.count();
    if (k < warm_up) continue;
    counts.controller.add(controller_count);
    counts.plant.add(plant_count);
    ++counts.frames;
  }
  return counts;
}

}  // namespace

// The counter itself: without it every count below would be zero whatever the code does.
TEST_CASE("the counting allocator counts operator new and Eigen's dynamic matrices", "[sim][heap]") {
  const HeapAllocationCount count;
  auto one = std::make_unique<int>(1);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(22);
  CHECK(count.count() == 2);
  CHECK(*one + v.size() == 23);
}

// [utest->dsn~frame-no-heap~1]
TEST_CASE("the F-15 controller frame and the plant step allocate no more than their bound", "[sim][heap]") {
  sim::F15RunOptions o;
  o.scenario = GENERATE(sim::F15Case::sim1, sim::F15Case::sim2);
  o.adaptation = GENERATE(true, false);
  INFO((o.scenario == sim::F15Case::sim1 ? "sim1" : "sim2") << (o.adaptation ? "" : " without adaptation"));
  // Warm-up: the first frames, in which a workspace may still grow to its size.
  const FrameHeapCounts counts = count_frames(o, 10);
  INFO("controller: at most " << counts.controller.max_per_frame << " allocations per frame, "
                              << counts.controller.total << " over " << counts.frames << " frames");
  INFO("plant: at most " << counts.plant.max_per_frame << " allocations per frame, " << counts.plant.total);
  REQUIRE(counts.frames > 1000);
  // The plant: none. The controller: the allocations that remain (dsn~frame-no-heap~1 names
  // them), exact at this commit, so that one more fails; lower it when one goes.
  const std::uint64_t controller_bound = o.adaptation ? 41 : 35;
  CHECK(counts.controller.max_per_frame <= controller_bound);
  CHECK(counts.plant.max_per_frame == 0);
}
