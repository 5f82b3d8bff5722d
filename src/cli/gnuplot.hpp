#pragma once
// Running gnuplot from the CLI (andi plot, andi sweep plot).
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "andi/sim/figures.hpp"

namespace andi::cli {

// The first executable file named `name` in a folder of PATH (empty entries skipped).
std::optional<std::filesystem::path> find_on_path(const std::string& name);

// Runs `gnuplot -e "png='<png>'" <script>` and returns its exit status (-1 if it did not exit).
int run_gnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& script,
                const std::filesystem::path& png);

// gnuplot from PATH, or nullopt after telling the user on stderr which Debian package brings it
// (`command` names the caller in the message).
std::optional<std::filesystem::path> gnuplot_or_explain(const std::string& command);

// Draws each figure from the runs' CSV logs (`csv_path_by_label`: label -> file) into
// out_dir/figN.png, with the gnuplot script out_dir/figN.gp that draws it. gnuplot draws into
// figN.png.partial, renamed into place when it succeeds (req~core-atomic-write~1); a failure is an
// Error naming the script. `on_figure(id, png, script)` is called after each figure is drawn.
void draw_figures(const std::filesystem::path& gnuplot, const std::vector<const sim::Figure*>& figures,
                  const std::map<std::string, std::string>& csv_path_by_label, const std::filesystem::path& out_dir,
                  const std::function<void(const sim::Figure&, const std::filesystem::path& png,
                                           const std::filesystem::path& script)>& on_figure = {});

}  // namespace andi::cli
