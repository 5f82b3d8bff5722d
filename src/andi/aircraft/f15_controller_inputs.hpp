#pragma once
// What the controller receives from the simulated truth (dsn~truth-controller-inputs~1): the
// ideal sensors' measurements of a plant evaluation and the onboard model's configuration of a
// truth configuration. A truth header (dsn~truth-model-wall~1): the controller cannot include
// it; sim/ assembles the closed loop with it, and the controller's tests build their operating
// points with it, without the closed loop.
#include "andi/aircraft/f15_plant.hpp"
#include "andi/aircraft/truth_side.hpp"
#include "andi/flightcontrol/measurements.hpp"
#include "andi/flightcontrol/onboard_model.hpp"

namespace andi::aircraft::f15 {

// What an ideal sensor set reads off the truth (dsn~eq53-rate-feedback~1; sim-setup: no sensor
// dynamics or errors): air data, body rates, attitude, altitude, and the specific force
// (aerodynamic plus thrust force over the mass).
flightcontrol::Measurements ideal_measurements(const PlantConfig& config, const PlantEvaluation& evaluation);

// What the controller's onboard model knows of a truth configuration: its mass properties, CG
// (dsn~eq47-rss~1), engine geometry, thrust and gravity; not its aerodynamic options, actuators
// or state.
flightcontrol::OnboardModelConfig onboard_config_for(const PlantConfig& plant);

}  // namespace andi::aircraft::f15
