#pragma once
// Options renamed by the command-line vocabulary (dsn~cli-vocabulary~1): the new spelling is the
// option --help shows; the old one stays for one release as a hidden alias that fills the same
// variable through the same checks and, when used, prints one line on stderr naming the new one.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

namespace andi::cli {

// The line an old spelling prints on stderr (the exit code is the command's own).
inline std::string deprecation_line(const std::string& old_name, const std::string& new_name) {
  return "andi: warning: " + old_name + " is deprecated, use " + new_name +
         " (the old spelling goes in the next release)\n";
}

struct RenamedOption {
  CLI::Option* current = nullptr;  // the new spelling, shown by --help
  CLI::Option* old = nullptr;      // the hidden alias
  // How many times either spelling was given.
  std::size_t count() const { return current->count() + old->count(); }
};

// Adds `name` (help: `description`) and its old spelling `old_name` to `sub`, both bound to
// `variable`; `configure` applies the checks (check, delimiter, expected, excludes...) to each.
// A required option cannot be marked required() on both: its command checks count() instead.
// [impl->dsn~cli-vocabulary~1]
template <typename T, typename Configure>
RenamedOption add_renamed_option(CLI::App& sub, const std::string& name, const std::string& old_name, T& variable,
                                 const std::string& description, Configure configure) {
  RenamedOption o;
  o.current = sub.add_option(name, variable, description);
  configure(o.current);
  o.old = sub.add_option(old_name, variable, "Old spelling of " + name);
  o.old->group("");
  // Before the checks, so that the line names the new spelling even when the value is refused;
  // once per use, also for an option of several values (START,END).
  auto printed = std::make_shared<bool>(false);
  o.old->each([printed, old_name, name](const std::string&) {
    if (*printed) return;
    *printed = true;
    std::cerr << deprecation_line(old_name, name);
  });
  // The new spelling's checks, refusing a value with its message under the new name: CLI11 gives a
  // hidden option's errors no name (": Value nan ..."). A ParseError, since a ValidationError
  // thrown in a validator would be renamed by CLI11 all the same.
  CLI::Option* current = o.current;
  o.old->check(CLI::Validator(
      [current, name](std::string& input) {
        for (int i = 0;; ++i) {
          const CLI::Validator* check = nullptr;
          try {
            check = current->get_validator(i);
          } catch (const CLI::OptionNotFound&) {
            return std::string();
          }
          const std::string refused = (*check)(input);
          if (!refused.empty()) throw CLI::ParseError(name + ": " + refused, CLI::ExitCodes::ValidationError);
        }
      },
      "", ""));
  configure(o.old);  // the shape (delimiter, expected) and again the checks, which the value has passed
  return o;
}

template <typename T>
RenamedOption add_renamed_option(CLI::App& sub, const std::string& name, const std::string& old_name, T& variable,
                                 const std::string& description) {
  return add_renamed_option(sub, name, old_name, variable, description, [](CLI::Option*) {});
}

}  // namespace andi::cli
