// `andi plot <sim1|sim2> [--figure figN]... [--from DIR] [--out-dir DIR]`: the figures of
// Section VI as PNG files, drawn by gnuplot from the runs' CSV logs.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <CLI/CLI.hpp>

#include "andi/core/text_file.hpp"
#include "andi/oracle/trajectory_compare.hpp"
#include "andi/sim/figures.hpp"
#include "cli/commands.hpp"
#include "cli/gnuplot.hpp"

namespace andi::cli {
namespace {

namespace fs = std::filesystem;

struct PlotArgs {
  std::string scenario;
  std::vector<std::string> figures;
  std::string from;
  std::string out_dir = "figures";
};

// The figures asked for, in the order of the paper; all of the scenario's when none is named.
std::vector<const sim::Figure*> selected_figures(const PlotArgs& args) {
  std::vector<const sim::Figure*> all = sim::figures_of_scenario(args.scenario);
  if (args.figures.empty()) return all;
  for (const std::string& id : args.figures) {
    const sim::Figure& f = sim::figure_by_id(id);
    if (f.scenario != args.scenario) {
      throw sim::FigureError(id + " is a figure of " + f.scenario + ", not of " + args.scenario);
    }
  }
  std::erase_if(all, [&](const sim::Figure* f) {
    return std::find(args.figures.begin(), args.figures.end(), f->id) == args.figures.end();
  });
  return all;
}

fs::path absolute_path(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

// [impl->req~cli-plot~1]
int plot_figures(const PlotArgs& args, const RunLogSource& run_log_csv) {
  const std::vector<const sim::Figure*> figures = selected_figures(args);
  if (args.from.empty() && !run_log_csv) {
    std::cerr << "andi plot: the F-15 runs are not available in this build (sim::run_f15 is not wired to andi\n"
                 "plot yet); give the runs' CSV logs with --from DIR (files <label>.csv, e.g. "
              << sim::run_label(args.scenario, sim::FigureRun::no_adaptation) << ".csv)\n";
    return kExitUsage;
  }
  const std::optional<fs::path> gnuplot = gnuplot_or_explain("andi plot");
  if (!gnuplot) return kExitUsage;

  // Every log is read and checked before anything is written.
  std::vector<sim::FigureRun> runs;
  for (const sim::Figure* f : figures) {
    for (sim::FigureRun run : sim::runs_of(*f)) {
      if (std::find(runs.begin(), runs.end(), run) == runs.end()) runs.push_back(run);
    }
  }
  std::sort(runs.begin(), runs.end());
  const fs::path out_dir = absolute_path(args.out_dir);
  std::map<std::string, std::string> csv_path_by_label;
  std::map<std::string, std::string> logs_to_write;  // label -> CSV text, for runs flown here
  for (sim::FigureRun run : runs) {
    const std::string label = sim::run_label(args.scenario, run);
    const bool flown_here = args.from.empty();
    const std::string path = flown_here ? (out_dir / (label + ".csv")).string()
                                        : absolute_path(fs::path(args.from) / (label + ".csv")).string();
    const std::string source = flown_here ? "run " + label : path;
    const std::string text = flown_here ? run_log_csv(label) : read_text_file(path);
    const oracle::Table log = oracle::parse_csv(text, source);
    if (log.rows() < 2) {
      throw sim::FigureError(source + ": " + std::to_string(log.rows()) + " rows; a figure needs at least 2");
    }
    for (const sim::Figure* f : figures) {
      const std::vector<sim::FigureRun> needed = sim::runs_of(*f);
      if (std::find(needed.begin(), needed.end(), run) != needed.end()) {
        sim::require_figure_columns(*f, run, log.columns, source);
      }
    }
    csv_path_by_label[label] = path;
    if (flown_here) logs_to_write[label] = text;
  }

  for (const auto& [label, text] : logs_to_write) {
    write_text_file_atomically(csv_path_by_label[label], text);
    std::cout << "log: " << csv_path_by_label[label] << "\n";
  }
  draw_figures(*gnuplot, figures, csv_path_by_label, out_dir,
               [](const sim::Figure& f, const fs::path& png, const fs::path& script) {
                 std::cout << f.id << ": " << png.string() << " (script " << script.string() << ")\n";
               });
  return kExitOk;
}

}  // namespace

void add_plot_command(CLI::App& app, int& exit_code, RunLogSource run_log_csv) {
  auto args = std::make_shared<PlotArgs>();
  std::vector<std::string> ids;
  for (const sim::Figure& f : sim::section_vi_figures()) ids.push_back(f.id);
  CLI::App* sub = app.add_subcommand(
      "plot",
      "Draw the figures of Section VI as PNG files with gnuplot (Debian package gnuplot-nox): sim1 gives\n"
      "Figs. 9-13, sim2 Figs. 14-18, with and without adaptation side by side (overlaid in the response\n"
      "panels, a) and b) columns in the control figures). Curves are in the logs' units: time s, angles deg,\n"
      "rates deg/s, nu_ad and Delta rad/s^2. Writes into --out-dir figN.png and figN.gp, the gnuplot script\n"
      "that draws it.");
  sub->add_option("scenario", args->scenario, "sim1 or sim2")->required()->check(CLI::IsMember({"sim1", "sim2"}));
  sub->add_option("--figure", args->figures, "A figure to draw, e.g. fig9 (repeatable; default: all of the scenario's)")
      ->check(CLI::IsMember(ids));
  sub->add_option("--from", args->from,
                  "Read the runs' logs from DIR/<label>.csv (labels sim1, sim1-no-adaptation, sim1-no-rss,\n"
                  "sim1-no-tvc, sim2, sim2-no-adaptation), as written by andi run --out");
  sub->add_option("--out-dir", args->out_dir, "Folder for the PNG files and scripts (default: figures)");
  sub->footer(
      "Example:\n"
      "  andi plot sim1 --from logs --out-dir figures            Figs. 9-13 from logs/sim1*.csv\n"
      "  andi plot sim2 --figure fig14 --from logs               Fig. 14 only, into figures/fig14.png");
  sub->callback([args, &exit_code, run_log_csv] { exit_code = plot_figures(*args, run_log_csv); });
}

}  // namespace andi::cli
