#pragma once
// Running gnuplot from the CLI (andi plot, andi sweep plot).
#include <filesystem>
#include <optional>
#include <string>

namespace andi::cli {

// The first executable file named `name` in a folder of PATH (empty entries skipped).
std::optional<std::filesystem::path> find_on_path(const std::string& name);

// Runs `gnuplot -e "png='<png>'" <script>` and returns its exit status (-1 if it did not exit).
int run_gnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& script,
                const std::filesystem::path& png);

// gnuplot from PATH, or nullopt after telling the user on stderr which Debian package brings it
// (`command` names the caller in the message).
std::optional<std::filesystem::path> gnuplot_or_explain(const std::string& command);

}  // namespace andi::cli
