#include "andi/oracle/frame_stages.hpp"

namespace andi::oracle {

const char* stage_name(FrameStage s) {
  switch (s) {
    case FrameStage::grid: return "grid";
    case FrameStage::command: return "command";
    case FrameStage::reference_model: return "reference model";
    case FrameStage::observer: return "tracking error and observer";
    case FrameStage::pseudocontrol: return "pseudocontrol";
    case FrameStage::network: return "NN";
    case FrameStage::inversion: return "inversion";
    case FrameStage::allocation: return "allocation";
    case FrameStage::actuators: return "actuators";
    case FrameStage::plant: return "plant";
    case FrameStage::unassigned: return "unassigned";
  }
  return "?";
}

// [impl->dsn~compare-stage-table~1]
const std::vector<StageRule>& stage_rules() {
  using S = FrameStage;
  static const std::vector<StageRule> rules{
      // The hedge and the reference state: nu_h enters the reference model (eq23, eq70).
      {"nu_h*", S::reference_model},
      {"*hedge*", S::reference_model},
      {"*_ref_*", S::reference_model},
      {"*_ref", S::reference_model},
      {"y_M*", S::reference_model},
      // The errors the pseudocontrol feeds back: E (eq26), Ehat (eq33), z (dsn~eq33-innovation~1).
      {"Ehat*", S::observer},
      {"E_hat*", S::observer},
      {"E_*", S::observer},
      {"z_*", S::observer},
      // The NN before the other nu_*: nu_ad and the weights (eq10, eq13).
      {"nu_ad*", S::network},
      {"W_*", S::network},
      {"V_norm*", S::network},
      {"mu_*", S::network},
      {"sigma*", S::network},
      {"nu_*", S::pseudocontrol},
      {"nu", S::pseudocontrol},
      {"Delta*", S::inversion},
      {"u_*", S::inversion},
      {"u", S::inversion},
      {"*_des_*", S::inversion},
      // Effector commands out of the allocation, before effector positions and before commands.
      {"delta_*_cmd*", S::allocation},
      {"nozzle_*_cmd*", S::allocation},
      {"T_a*", S::allocation},
      {"delta_*", S::actuators},
      {"nozzle_*", S::actuators},
      {"actuator_*", S::actuators},
      {"*_cmd_*", S::command},
      {"*_cmd", S::command},
      {"phi*", S::plant},
      {"theta*", S::plant},
      {"psi*", S::plant},
      {"p_*", S::plant},
      {"q_*", S::plant},
      {"r_*", S::plant},
      {"alpha*", S::plant},
      {"beta*", S::plant},
      {"V_*", S::plant},
      {"airspeed*", S::plant},
      {"h_*", S::plant},
      {"altitude*", S::plant},
      {"mach*", S::plant},
      {"x_*", S::plant},
      {"y_*", S::plant}};
  return rules;
}

bool glob_match(const std::string& pattern, const std::string& name) {
  // Iterative matching with one backtrack point per `*`.
  std::size_t p = 0, n = 0, star = std::string::npos, resume = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = n;
    } else if (p < pattern.size() && pattern[p] == name[n]) {
      ++p;
      ++n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

// [impl->req~compare-stages~1]
FrameStage stage_of_column(const std::string& name) {
  for (const auto& rule : stage_rules()) {
    if (glob_match(rule.pattern, name)) return rule.stage;
  }
  return FrameStage::unassigned;
}

}  // namespace andi::oracle
