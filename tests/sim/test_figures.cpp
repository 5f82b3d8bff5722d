#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "andi/core/text_file.hpp"
#include "andi/sim/figures.hpp"
#include "andi/sim/f15_log_schema.hpp"

namespace {

using andi::sim::FigureRun;

std::map<std::string, std::string> logs_of(const std::string& scenario, const std::string& folder) {
  std::map<std::string, std::string> paths;
  for (FigureRun run : {FigureRun::adaptive, FigureRun::no_adaptation, FigureRun::no_rss, FigureRun::no_tvc}) {
    const std::string label = andi::sim::run_label(scenario, run);
    paths[label] = folder + "/" + label + ".csv";
  }
  return paths;
}

}  // namespace

// [utest->dsn~figure-panels~1]
TEST_CASE("figures: Figs. 9-18 in order, each panel grid full, every column drawn is one the F-15 log has",
          "[sim][figures]") {
  const std::vector<std::string> header = andi::sim::f15_log_schema().names();
  REQUIRE(header.size() ==
          74);  // 16 states and commands, 4 truth terms, 2 x 8 effectors, 5 x 3 signals, 5 + 6 + 4, 8 limit flags
  const auto& figures = andi::sim::section_vi_figures();
  REQUIRE(figures.size() == 10);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const auto& f = figures[i];
    CAPTURE(f.id);
    CHECK(f.id == "fig" + std::to_string(9 + i));
    CHECK(f.scenario == (i < 5 ? "sim1" : "sim2"));
    CHECK(static_cast<int>(f.panels.size()) == f.rows * f.columns);
    for (const auto& p : f.panels) {
      CHECK_FALSE(p.curves.empty());
      CHECK(p.y_label.find('(') != std::string::npos);  // units in every y label
    }
    for (FigureRun run : andi::sim::runs_of(f)) {
      CHECK_NOTHROW(andi::sim::require_figure_columns(f, run, header, "f15 log"));
    }
  }
}

// [utest->dsn~figure-panels~1]
TEST_CASE("figures: the runs side by side are those of dsn~fig9-run-configurations~1", "[sim][figures]") {
  using andi::sim::figure_by_id;
  using andi::sim::runs_of;
  const std::vector<FigureRun> all_four{FigureRun::adaptive, FigureRun::no_adaptation, FigureRun::no_rss,
                                        FigureRun::no_tvc};
  const std::vector<FigureRun> with_without{FigureRun::adaptive, FigureRun::no_adaptation};
  CHECK(runs_of(figure_by_id("fig9")) == all_four);
  for (const char* id : {"fig10", "fig11", "fig12", "fig14", "fig15", "fig16", "fig17"}) {
    CAPTURE(id);
    CHECK(runs_of(figure_by_id(id)) == with_without);
  }
  // nu_ad is identically zero without adaptation: Figs. 13 and 18 draw the adaptive run only.
  CHECK(runs_of(figure_by_id("fig13")) == std::vector<FigureRun>{FigureRun::adaptive});
  CHECK(runs_of(figure_by_id("fig18")) == std::vector<FigureRun>{FigureRun::adaptive});
  // The control figures: a) adaptive in the left column, b) non-adaptive in the right one.
  for (const char* id : {"fig11", "fig12", "fig16", "fig17"}) {
    const auto& f = figure_by_id(id);
    CAPTURE(id);
    REQUIRE(f.columns == 2);
    for (std::size_t i = 0; i < f.panels.size(); ++i) {
      const FigureRun expected = i % 2 == 0 ? FigureRun::adaptive : FigureRun::no_adaptation;
      for (const auto& c : f.panels[i].curves) CHECK(c.run == expected);
    }
  }
  CHECK(andi::sim::columns_of(figure_by_id("fig13"), FigureRun::adaptive) ==
        std::vector<std::string>{"t_s", "Delta_alpha_rad_s2", "nu_ad_alpha_rad_s2", "Delta_p_s_rad_s2",
                                 "nu_ad_p_s_rad_s2", "Delta_beta_rad_s2", "nu_ad_beta_rad_s2"});
  CHECK(andi::sim::run_label("sim1", FigureRun::no_tvc) == "sim1-no-tvc");
  CHECK(andi::sim::run_label("sim2", FigureRun::adaptive) == "sim2");
  CHECK(andi::sim::figures_of_scenario("sim2").front()->id == "fig14");
  CHECK_THROWS_WITH(figure_by_id("fig8"), Catch::Contains("no figure 'fig8'") && Catch::Contains("fig18"));
  CHECK_THROWS_AS(andi::sim::figures_of_scenario("sim3"), andi::sim::FigureError);
}

// [utest->req~cli-plot~1]
TEST_CASE("figures: a log without a drawn column is refused, naming the log and the column", "[sim][figures]") {
  std::vector<std::string> header = andi::sim::f15_log_schema().names();
  header.erase(std::find(header.begin(), header.end(), "delta_DT_deg"));
  const auto& fig11 = andi::sim::figure_by_id("fig11");
  CHECK_THROWS_WITH(andi::sim::require_figure_columns(fig11, FigureRun::no_adaptation, header, "logs/x.csv"),
                    "logs/x.csv: no column 'delta_DT_deg', which fig11 draws");
  CHECK_NOTHROW(andi::sim::require_figure_columns(andi::sim::figure_by_id("fig9"), FigureRun::adaptive, header, "x"));
}

// [utest->req~cli-plot~1]
TEST_CASE("figures: the gnuplot script is deterministic, draws every curve from its run's log, quotes paths",
          "[sim][figures]") {
  const auto& fig9 = andi::sim::figure_by_id("fig9");
  const std::string script = andi::sim::gnuplot_script(fig9, logs_of("sim1", "/logs"), "/out/fig9.png");
  // Byte-identical for the same arguments, and different where an argument differs.
  CHECK(script == andi::sim::gnuplot_script(fig9, logs_of("sim1", "/logs"), "/out/fig9.png"));
  CHECK(script != andi::sim::gnuplot_script(fig9, logs_of("sim1", "/logs2"), "/out/fig9.png"));
  CHECK(script.find("set terminal pngcairo size 1000,560") != std::string::npos);
  CHECK(script.find("if (!exists(\"png\")) png = '/out/fig9.png'\nset terminal") != std::string::npos);
  CHECK(script.find("plot '/logs/sim1.csv' using 't_s':'alpha_deg' with lines lc rgb '#0072B2' lw 1.5 dt 1 "
                    "title 'alpha, with NN/PCH', \\\n     '/logs/sim1-no-adaptation.csv' using 't_s':'alpha_deg'") !=
        std::string::npos);
  for (const auto& curve : fig9.panels.front().curves) {
    const std::string label = andi::sim::run_label("sim1", curve.run);
    CHECK(script.find("'/logs/" + label + ".csv' using 't_s':'" + curve.column + "'") != std::string::npos);
  }
  // One plot command per panel, inside one multiplot of the figure's grid.
  const auto& fig11 = andi::sim::figure_by_id("fig11");
  const std::string grid = andi::sim::gnuplot_script(fig11, logs_of("sim1", "/logs"), "/out/fig11.png");
  CHECK(grid.find("set multiplot layout 4,2 title") != std::string::npos);
  std::size_t plots = 0;
  for (std::size_t at = grid.find("\nplot "); at != std::string::npos; at = grid.find("\nplot ", at + 1)) ++plots;
  CHECK(plots == fig11.panels.size());
  // A quote in a path is doubled (gnuplot's single-quoted strings).
  auto quoted_logs = logs_of("sim1", "/it's");
  CHECK(andi::sim::gnuplot_script(fig9, quoted_logs, "/o.png").find("'/it''s/sim1.csv'") != std::string::npos);
  // A figure whose run is missing from the map is refused.
  auto missing = logs_of("sim1", "/logs");
  missing.erase("sim1-no-tvc");
  CHECK_THROWS_WITH(andi::sim::gnuplot_script(fig9, missing, "/o.png"), "fig9 needs the log of run 'sim1-no-tvc'");
}
