#pragma once
// The stages of one control frame (Fig. 1 and Fig. 5), in the order the data flows:
// command -> hedged reference model -> tracking error and observer -> pseudocontrol -> NN ->
// inversion -> allocation -> actuators -> plant. A log column belongs to a stage by its name
// (dsn~compare-stage-table~1), so that a comparison can be read in that order and can name the
// first stage that departs (req~compare-stages~1). docs/architecture.md walks one frame of each
// controller through the files, stage by stage, with this enum as its index.
#include <string>
#include <vector>

namespace andi::oracle {

enum class FrameStage {
  grid,             // the first column (time)
  command,          // y_c: pilot or scenario command
  reference_model,  // y_M and the hedge nu_h that feeds it (eq23, eq70)
  observer,         // tracking error E and its estimate Ehat (eq26, eq33)
  pseudocontrol,    // nu, nu_rm, nu_dc (eq27)
  network,          // NN output nu_ad and weights (eq10, eq13)
  inversion,        // control u from the inversion, inversion error Delta (eq4, eq9, eq68)
  allocation,       // effector commands from T_a, schedules, nozzle priority (eq63-eq65, fig3)
  actuators,        // effector positions (tab2)
  plant,            // the aircraft's or benchmark's state
  unassigned,       // a name the table does not know (reported last)
};

const char* stage_name(FrameStage s);

// One rule of the table: a glob (`*` matches any run of characters) on the column name.
struct StageRule {
  const char* pattern;
  FrameStage stage;
};

// The rules in the order they are tried; the first that matches decides.
const std::vector<StageRule>& stage_rules();

// The stage of a (non-grid) column: the first rule that matches, unassigned if none.
FrameStage stage_of_column(const std::string& name);

// `*` glob match of a whole name.
bool glob_match(const std::string& pattern, const std::string& name);

}  // namespace andi::oracle
