// A log column's stage of the control frame from its name (dsn~compare-stage-table~1).
#include <catch2/catch.hpp>

#include "andi/oracle/frame_stages.hpp"

using andi::oracle::FrameStage;
using andi::oracle::stage_of_column;

// [utest->dsn~compare-stage-table~1]
TEST_CASE("frame stages: the benchmark log's columns, in the frame's order", "[oracle][compare]") {
  CHECK(stage_of_column("phi_cmd_rad") == FrameStage::command);
  CHECK(stage_of_column("phi_ref_rad") == FrameStage::reference_model);
  CHECK(stage_of_column("p_ref_rad_s") == FrameStage::reference_model);  // not the plant's p
  CHECK(stage_of_column("E_phi_rad") == FrameStage::observer);
  CHECK(stage_of_column("Ehat_p_rad_s") == FrameStage::observer);
  CHECK(stage_of_column("nu_rad_s2") == FrameStage::pseudocontrol);
  CHECK(stage_of_column("nu_dc_rad_s2") == FrameStage::pseudocontrol);
  CHECK(stage_of_column("nu_rm_rad_s2") == FrameStage::pseudocontrol);
  CHECK(stage_of_column("nu_ad_rad_s2") == FrameStage::network);  // before the other nu_*
  CHECK(stage_of_column("W_norm") == FrameStage::network);
  CHECK(stage_of_column("V_norm") == FrameStage::network);
  CHECK(stage_of_column("u_rad_s2") == FrameStage::inversion);
  CHECK(stage_of_column("Delta_seen_rad_s2") == FrameStage::inversion);
  CHECK(stage_of_column("phi_rad") == FrameStage::plant);
  CHECK(stage_of_column("p_rad_s") == FrameStage::plant);
  CHECK(FrameStage::reference_model < FrameStage::pseudocontrol);
  CHECK(FrameStage::inversion < FrameStage::allocation);
  CHECK(FrameStage::actuators < FrameStage::plant);
}

// [utest->dsn~compare-stage-table~1]
TEST_CASE("frame stages: effector commands are the allocation's, positions the actuators', unknown names shown last",
          "[oracle][compare]") {
  CHECK(stage_of_column("delta_e_cmd_rad") == FrameStage::allocation);
  CHECK(stage_of_column("nozzle_pitch_left_cmd_rad") == FrameStage::allocation);
  CHECK(stage_of_column("delta_e_rad") == FrameStage::actuators);
  CHECK(stage_of_column("p_s_cmd_rad_s") == FrameStage::command);
  CHECK(stage_of_column("nu_h_alpha_rad_s2") == FrameStage::reference_model);
  CHECK(stage_of_column("alpha_rad") == FrameStage::plant);
  CHECK(stage_of_column("mystery") == FrameStage::unassigned);
}

// [utest->dsn~compare-stage-table~1]
TEST_CASE("frame stages: glob matching", "[oracle][compare]") {
  using andi::oracle::glob_match;
  CHECK(glob_match("*_ref_*", "p_ref_rad_s"));
  CHECK_FALSE(glob_match("*_ref_*", "p_rad_s"));
  CHECK(glob_match("nu", "nu"));
  CHECK_FALSE(glob_match("nu", "nu_x"));
  CHECK(glob_match("delta_*_cmd*", "delta_a_cmd_rad"));
  CHECK(glob_match("*", ""));
  CHECK(glob_match("a*b*c", "aXbYbZc"));
  CHECK_FALSE(glob_match("a*b*c", "aXbYbZ"));
}
