#include "andi/sim/figures.hpp"

#include <algorithm>
#include <array>

namespace andi::sim {
namespace {

constexpr const char* kTimeColumn = "t_s";

// Colours (Okabe-Ito, readable for colour-blind readers): one per run in the response figures,
// one per nozzle in the thrust-vector figures.
constexpr const char* kBlue = "#0072B2";
constexpr const char* kVermillion = "#D55E00";
constexpr const char* kGreen = "#009E73";
constexpr const char* kPurple = "#CC79A7";
constexpr const char* kOrange = "#E69F00";
constexpr const char* kBlack = "#000000";

const char* run_colour(FigureRun run) {
  switch (run) {
    case FigureRun::adaptive: return kBlue;
    case FigureRun::no_adaptation: return kVermillion;
    case FigureRun::no_rss: return kGreen;
    case FigureRun::no_tvc: return kPurple;
  }
  return kBlack;
}

const char* run_legend(FigureRun run) {
  switch (run) {
    case FigureRun::adaptive: return "with NN/PCH";
    case FigureRun::no_adaptation: return "without NN/PCH";
    case FigureRun::no_rss: return "without RSS";
    case FigureRun::no_tvc: return "without TVC";
  }
  return "";
}

// A response panel (Figs. 9, 10, 14, 15): the signal of each run, then the command and the
// adaptive run's hedged reference (the reference of the non-adaptive runs is unhedged and
// equals the reference model's response to the command, dsn~sim-setup-nonadaptive~1).
Panel response_panel(const std::string& title, const std::string& y_label, const std::string& signal,
                     const std::string& command, const std::string& hedged_reference,
                     const std::vector<FigureRun>& runs) {
  Panel panel{title, y_label, {}};
  for (FigureRun run : runs) {
    panel.curves.push_back({run, signal, std::string(title) + ", " + run_legend(run), run_colour(run), false});
  }
  panel.curves.push_back({FigureRun::adaptive, command, "command", kBlack, true});
  panel.curves.push_back({FigureRun::adaptive, hedged_reference, "hedged reference, with NN/PCH", kOrange, true});
  return panel;
}

const char* subfigure_title(FigureRun run) {
  return run == FigureRun::adaptive ? "a) With NN/PCH adaptation" : "b) Without NN/PCH adaptation";
}

// Figs. 11 and 16: one panel per aerodynamic surface, achieved position and allocated command,
// a) adaptive in the left column, b) non-adaptive in the right one.
std::vector<Panel> aerodynamic_surface_panels() {
  constexpr std::array<const char*, 4> surfaces{"delta_a", "delta_e", "delta_DT", "delta_r"};
  std::vector<Panel> panels;
  for (const char* surface : surfaces) {
    for (FigureRun run : {FigureRun::adaptive, FigureRun::no_adaptation}) {
      const std::string name(surface);
      panels.push_back({std::string(subfigure_title(run)) + ": " + name,
                        name + " (deg)",
                        {{run, name + "_deg", name + " position", kBlue, false},
                         {run, name + "_cmd_deg", name + " command", kBlack, true}}});
    }
  }
  return panels;
}

// Figs. 12 and 17: the pitch pair and the yaw pair of nozzle deflections (the paper compares
// delta_p1 with delta_p2 and delta_y1 with delta_y2), positions and commands, a) left, b) right.
std::vector<Panel> thrust_vector_panels() {
  std::vector<Panel> panels;
  for (const char* axis : {"p", "y"}) {
    for (FigureRun run : {FigureRun::adaptive, FigureRun::no_adaptation}) {
      const std::string one = std::string("delta_") + axis + "1";
      const std::string two = std::string("delta_") + axis + "2";
      const std::string plane = axis[0] == 'p' ? "pitch" : "yaw";
      panels.push_back({std::string(subfigure_title(run)) + ": " + plane + " vectoring",
                        one + ", " + two + " (deg)",
                        {{run, one + "_deg", one + " position", kBlue, false},
                         {run, two + "_deg", two + " position", kVermillion, false},
                         {run, one + "_cmd_deg", one + " command", kBlue, true},
                         {run, two + "_cmd_deg", two + " command", kVermillion, true}}});
    }
  }
  return panels;
}

// Figs. 13 and 18: nu_ad against the true inversion error Delta of
// dsn~fig13-true-inversion-error~1, adaptive run, in the paper's order pitch, roll, yaw.
std::vector<Panel> nn_output_panels() {
  constexpr std::array<std::array<const char*, 2>, 3> channels{{{"pitch", "alpha"}, {"roll", "p_s"}, {"yaw", "beta"}}};
  std::vector<Panel> panels;
  for (const auto& [name, channel] : channels) {
    const std::string c(channel);
    panels.push_back({std::string(name) + " channel (" + c + ")",
                      "nu_ad, Delta (rad/s^2)",
                      {{FigureRun::adaptive, "Delta_" + c + "_rad_s2", "Delta (true inversion error)", kBlack, false},
                       {FigureRun::adaptive, "nu_ad_" + c + "_rad_s2", "nu_ad (NN output)", kBlue, false}}});
  }
  return panels;
}

std::vector<Figure> build_figures() {
  const std::vector<FigureRun> all_four{FigureRun::adaptive, FigureRun::no_adaptation, FigureRun::no_rss,
                                        FigureRun::no_tvc};
  const std::vector<FigureRun> with_without{FigureRun::adaptive, FigureRun::no_adaptation};
  const auto alpha = [](const std::vector<FigureRun>& runs) {
    return response_panel("alpha", "alpha (deg)", "alpha_deg", "alpha_c_deg", "alpha_M_deg", runs);
  };
  const std::vector<Panel> roll_and_sideslip{
      response_panel("p_s", "p_s (deg/s)", "p_s_deg_s", "p_s_c_deg_s", "p_M_deg_s", with_without),
      response_panel("beta", "beta (deg)", "beta_deg", "beta_c_deg", "beta_M_deg", with_without)};
  const std::string high_alpha = "for a high-alpha command with/without NN adaptation";
  const std::string alpha_roll = "for alpha/p_s command with/without NN adaptation";
  return {
      {"fig9", "sim1", "Aircraft alpha responses " + high_alpha, 1, 1, {alpha(all_four)}},
      {"fig10", "sim1", "Aircraft p_s and beta responses " + high_alpha, 2, 1, roll_and_sideslip},
      {"fig11", "sim1", "Aerodynamic control deflections " + high_alpha, 4, 2, aerodynamic_surface_panels()},
      {"fig12", "sim1", "Thrust vector controls " + high_alpha, 2, 2, thrust_vector_panels()},
      {"fig13", "sim1", "NN adaptation signal nu_ad(t) and Delta(t) in pitch, roll, and yaw channels", 3, 1,
       nn_output_panels()},
      {"fig14", "sim2", "Aircraft alpha responses " + alpha_roll, 1, 1, {alpha(with_without)}},
      {"fig15", "sim2", "Aircraft p_s and beta responses " + alpha_roll, 2, 1, roll_and_sideslip},
      {"fig16", "sim2", "Aerodynamic control deflections " + alpha_roll, 4, 2, aerodynamic_surface_panels()},
      {"fig17", "sim2", "Thrust vector controls " + alpha_roll, 2, 2, thrust_vector_panels()},
      {"fig18", "sim2",
       "NN adaptation signal nu_ad(t) and Delta(t) in pitch, roll, and yaw channels for alpha/p_s command", 3, 1,
       nn_output_panels()},
  };
}

// A gnuplot single-quoted string: inside one, a quote is written twice.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

std::string known_ids() {
  std::string ids;
  for (const Figure& f : section_vi_figures()) ids += (ids.empty() ? "" : ", ") + f.id;
  return ids;
}

}  // namespace

std::string run_label(std::string_view scenario, FigureRun run) {
  std::string label(scenario);
  switch (run) {
    case FigureRun::adaptive: break;
    case FigureRun::no_adaptation: label += "-no-adaptation"; break;
    case FigureRun::no_rss: label += "-no-rss"; break;
    case FigureRun::no_tvc: label += "-no-tvc"; break;
  }
  return label;
}

// [impl->dsn~figure-panels~1]
const std::vector<Figure>& section_vi_figures() {
  static const std::vector<Figure> figures = build_figures();
  return figures;
}

const Figure& figure_by_id(std::string_view id) {
  for (const Figure& f : section_vi_figures()) {
    if (f.id == id) return f;
  }
  throw FigureError("no figure '" + std::string(id) + "' (known: " + known_ids() + ")");
}

std::vector<const Figure*> figures_of_scenario(std::string_view scenario) {
  std::vector<const Figure*> out;
  for (const Figure& f : section_vi_figures()) {
    if (f.scenario == scenario) out.push_back(&f);
  }
  if (out.empty()) throw FigureError("no figures for scenario '" + std::string(scenario) + "' (known: sim1, sim2)");
  return out;
}

std::vector<FigureRun> runs_of(const Figure& figure) {
  std::vector<FigureRun> runs;
  for (const Panel& p : figure.panels) {
    for (const Curve& c : p.curves) runs.push_back(c.run);
  }
  std::sort(runs.begin(), runs.end());
  runs.erase(std::unique(runs.begin(), runs.end()), runs.end());
  return runs;
}

std::vector<std::string> columns_of(const Figure& figure, FigureRun run) {
  std::vector<std::string> columns{kTimeColumn};
  for (const Panel& p : figure.panels) {
    for (const Curve& c : p.curves) {
      if (c.run == run && std::find(columns.begin(), columns.end(), c.column) == columns.end()) {
        columns.push_back(c.column);
      }
    }
  }
  return columns;
}

void require_figure_columns(const Figure& figure, FigureRun run, const std::vector<std::string>& header,
                            const std::string& log_name) {
  for (const std::string& column : columns_of(figure, run)) {
    if (std::find(header.begin(), header.end(), column) == header.end()) {
      throw FigureError(log_name + ": no column '" + column + "', which " + figure.id + " draws");
    }
  }
}

// [impl->req~cli-plot~1]
std::string gnuplot_script(const Figure& figure, const std::map<std::string, std::string>& csv_path_by_label,
                           const std::string& default_png_path) {
  const auto csv_of = [&](FigureRun run) -> const std::string& {
    const std::string label = run_label(figure.scenario, run);
    const auto it = csv_path_by_label.find(label);
    if (it == csv_path_by_label.end()) throw FigureError(figure.id + " needs the log of run '" + label + "'");
    return it->second;
  };
  const int width_px = figure.columns == 1 ? 1000 : 760 * figure.columns;
  const int height_px = figure.rows == 1 ? 560 : 280 * figure.rows + 60;

  std::string s;
  s += "# " + figure.id + " of Shin, Calise and Johnson (2008), Section VI, drawn from andi's CSV logs.\n";
  s += "# Written by `andi plot` (req~cli-plot~1, panels of dsn~figure-panels~1).\n";
  s += "# Render: gnuplot THIS_FILE, or gnuplot -e \"png='other.png'\" THIS_FILE\n";
  s += "if (!exists(\"png\")) png = " + quoted(default_png_path) + "\n";
  s += "set terminal pngcairo size " + std::to_string(width_px) + "," + std::to_string(height_px) +
       " noenhanced font \"sans,10\"\n";
  s += "set output png\n";
  s += "set datafile separator comma\n";
  s += "set grid\n";
  s += "set key outside right top\n";
  s += "set autoscale xfix\n";
  s += "set xlabel 't (s)'\n";
  s += "set multiplot layout " + std::to_string(figure.rows) + "," + std::to_string(figure.columns) + " title " +
       quoted(figure.id + ": " + figure.title) + "\n";
  for (const Panel& panel : figure.panels) {
    s += "set title " + quoted(panel.title) + "\n";
    s += "set ylabel " + quoted(panel.y_label) + "\n";
    s += "plot";
    for (std::size_t i = 0; i < panel.curves.size(); ++i) {
      const Curve& c = panel.curves[i];
      s += (i ? ", \\\n     " : " ") + quoted(csv_of(c.run)) + " using " + quoted(kTimeColumn) + ":" +
           quoted(c.column) + " with lines lc rgb " + quoted(c.colour) + " lw 1.5 dt " + (c.dashed ? "2" : "1") +
           " title " + quoted(c.legend);
    }
    s += "\n";
  }
  s += "unset multiplot\n";
  s += "unset output\n";
  return s;
}

}  // namespace andi::sim
