#pragma once
// dsn~truth-model-wall~1: every header of the simulated truth (f15_truth_aero.hpp,
// f15_plant.hpp, f15_trim.hpp) includes this one. The controller's code, the target
// andi_flightcontrol (src/andi/flightcontrol/CMakeLists.txt), is compiled with
// ANDI_CONTROLLER_SIDE defined, so that any include of a truth header there, direct or through
// another header, stops the build here (the wall, docs/architecture.md).
#ifdef ANDI_CONTROLLER_SIDE
#error \
    "dsn~truth-model-wall~1: a header of the simulated truth is included in controller code (src/andi/flightcontrol/); the controller may include the shared aircraft headers only (docs/architecture.md, The wall)"
#endif
