#pragma once
// The figures of Section VI (Figs. 9-18) as data, and the gnuplot script that draws one of them
// from the CSV logs of the F-15 runs (req~cli-plot~1). Which signals each panel shows and which
// runs stand side by side is dsn~figure-panels~1; the runs are those of
// dsn~fig9-run-configurations~1. Works on CSV logs alone: nothing here runs a simulation.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "andi/core/error.hpp"

namespace andi::sim {

// A figure request that cannot be met: an unknown figure, a figure of the other scenario, a
// missing run or a log without a column the figure draws (the message names it).
class FigureError : public Error {
 public:
  using Error::Error;
};

// The runs of a scenario that the figures compare (dsn~fig9-run-configurations~1).
enum class FigureRun { adaptive, no_adaptation, no_rss, no_tvc };

// The scenario label of a run, which is also its log's file stem: "sim1", "sim1-no-adaptation",
// "sim1-no-rss", "sim1-no-tvc", "sim2", "sim2-no-adaptation".
std::string run_label(std::string_view scenario, FigureRun run);

// One line of a panel: a logged column of one run.
struct Curve {
  FigureRun run = FigureRun::adaptive;
  std::string column;  // CSV column, units in the name
  std::string legend;
  std::string colour;  // "#rrggbb"
  bool dashed = false;
};

struct Panel {
  std::string title;
  std::string y_label;  // with units
  std::vector<Curve> curves;
};

struct Figure {
  std::string id;        // "fig9" .. "fig18"
  std::string scenario;  // "sim1" or "sim2"
  std::string title;     // the paper's caption
  int rows = 1;          // panel grid, filled row by row
  int columns = 1;
  std::vector<Panel> panels;
};

// Figs. 9-18 in order.
const std::vector<Figure>& section_vi_figures();

// The figure with this id; throws FigureError naming the id and the known ones.
const Figure& figure_by_id(std::string_view id);

// The figures of one scenario ("sim1": Figs. 9-13, "sim2": Figs. 14-18), in order; throws
// FigureError for another scenario name.
std::vector<const Figure*> figures_of_scenario(std::string_view scenario);

// The runs a figure draws from, in FigureRun order, each once.
std::vector<FigureRun> runs_of(const Figure& figure);

// The columns a figure reads from the log of `run` (the time column first), each once.
std::vector<std::string> columns_of(const Figure& figure, FigureRun run);

// Throws FigureError naming the log and the first column the figure needs from `run` that
// `header` (a log's column names) lacks.
void require_figure_columns(const Figure& figure, FigureRun run, const std::vector<std::string>& header,
                            const std::string& log_name);

// The gnuplot script that renders `figure` as a PNG (terminal pngcairo) from the logs in
// `csv_path_by_label` (run label -> CSV path; every run of the figure must be there, or
// FigureError). The PNG goes to the gnuplot variable `png` when it is defined (`gnuplot -e
// "png='x.png'" script`), else to `default_png_path`. The same arguments give the same bytes.
std::string gnuplot_script(const Figure& figure, const std::map<std::string, std::string>& csv_path_by_label,
                           const std::string& default_png_path);

}  // namespace andi::sim
