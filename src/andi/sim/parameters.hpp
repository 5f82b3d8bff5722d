#pragma once
// Every open choice of the F-15 controller and plant, and every option of an F-15 run, by a
// dotted name (dsn~sweep-parameters~1): `andi run sim1 --set controller.roll_q=10`, the sweep
// files of `andi sweep`. Each has a unit, a valid range and its default in the scenario.
#include <string>
#include <utility>
#include <vector>

#include "andi/sim/f15_run.hpp"

namespace andi::sim {

struct RunParameter {
  std::string name;  // e.g. "controller.roll_q"
  std::string unit;  // "1/s", "deg/s", "1" (dimensionless), "0/1" (a switch)
  std::string description;
  double low = 0.0, high = 0.0;
  bool low_open = false;  // (low, high] instead of [low, high]
  bool whole = false;     // a whole number (seeds, counts, switches)
  double (*get)(const F15RunOptions&) = nullptr;
  void (*set)(F15RunOptions&, double) = nullptr;
};

// The table, in a fixed order.
const std::vector<RunParameter>& f15_run_parameters();

// The parameter of that name; throws andi::Error naming the known ones otherwise.
const RunParameter& f15_run_parameter(const std::string& name);

// Checks a value against the parameter's range (and wholeness); throws andi::Error naming the
// parameter, the value and the range.
void check_run_parameter(const RunParameter& p, double value);

// Sets a parameter after check_run_parameter.
void set_run_parameter(F15RunOptions& options, const std::string& name, double value);

// "name=value" split and parsed (value a finite number); throws andi::Error otherwise.
std::pair<std::string, double> parse_parameter_assignment(const std::string& text);

// The parameters whose value in `options` differs from `reference`, as (name, value).
std::vector<std::pair<std::string, double>> changed_run_parameters(const F15RunOptions& options,
                                                                   const F15RunOptions& reference);

// The shortest text that reads back to the same double (std::to_chars), for logs and sweeps.
std::string shortest_number(double value);

// The named configurations of dsn~f15-calibration-protocol~1: "calibrated" (the defaults, no
// change) and "first-choices" (the open choices as they were before the calibration).
struct NamedConfiguration {
  std::string name, description;
  std::vector<std::pair<std::string, double>> values;
};
const std::vector<NamedConfiguration>& named_configurations();
// Applies a named configuration; throws andi::Error naming the known ones for an unknown name.
void apply_named_configuration(F15RunOptions& options, const std::string& name);

// `andi sweep --list-parameters`: one line per parameter with unit, default (in `defaults`) and range.
std::string format_run_parameters(const F15RunOptions& defaults);

}  // namespace andi::sim
