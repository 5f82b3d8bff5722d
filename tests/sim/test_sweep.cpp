#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "andi/core/text_file.hpp"
#include "andi/sim/sweep.hpp"

namespace sim = andi::sim;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) { return andi::read_text_file(p); }

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("andi-sweep-test-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A small sim2 sweep: 2 grid values x 2 draws.
const char* kSmall = R"({"scenario": "sim2", "parameters": [
  {"name": "controller.roll_q", "grid": [3.3, 10]},
  {"name": "truth.damping_scale", "uniform": [0.5, 1.5]},
  {"name": "plant_substeps", "grid": [1]}], "samples": 2, "seed": 7})";

}  // namespace

// [utest->dsn~sweep-runs~1]
TEST_CASE("sweep: cases are the grid's product times the draws, with the last grid parameter fastest") {
  const sim::SweepSpec spec = sim::parse_sweep(kSmall, "small.json");
  REQUIRE(sweep_case_count(spec) == 4);
  const auto c0 = sim::sweep_case_values(spec, 0), c1 = sim::sweep_case_values(spec, 1),
             c2 = sim::sweep_case_values(spec, 2);
  CHECK(c0[0] == 3.3);
  CHECK(c1[0] == 3.3);  // the second draw of the same grid point
  CHECK(c2[0] == 10.0);
  CHECK(c0[2] == 1.0);
  CHECK(c0[1] != c1[1]);
  for (long long i = 0; i < 4; ++i) {
    const double d = sim::sweep_case_values(spec, i)[1];
    CHECK(d >= 0.5);
    CHECK(d < 1.5);
    CHECK(sim::sweep_case_values(spec, i) == sim::sweep_case_values(spec, i));  // a function of (seed, index) alone
  }
  // Normal draws over many cases have the stated mean and deviation (4 sigma of the estimate).
  const sim::SweepSpec normal = sim::parse_sweep(
      R"({"scenario": "sim2", "parameters": [{"name": "truth.damping_scale", "normal": [1, 0.1]}], "samples": 4000})", "n");
  double sum = 0, sq = 0;
  for (long long i = 0; i < 4000; ++i) {
    const double v = sim::sweep_case_values(normal, i)[0];
    sum += v;
    sq += v * v;
  }
  const double mean = sum / 4000, sd = std::sqrt(sq / 4000 - mean * mean);
  CHECK(std::abs(mean - 1.0) < 4 * 0.1 / std::sqrt(4000.0));
  CHECK(std::abs(sd - 0.1) < 4 * 0.1 / std::sqrt(2 * 4000.0));
}

// [utest->dsn~sweep-runs~1]
TEST_CASE("sweep: bad files are refused with the file and the reason") {
  auto refused = [](const std::string& text, const std::string& why) {
    CHECK_THROWS_WITH(sim::parse_sweep(text, "bad.json"), Catch::Contains("bad.json") && Catch::Contains(why));
  };
  refused(R"([1])", "a JSON object");
  refused(R"({"scenario": "sim2", "parameters": [], "x": 1})", "unknown key 'x'");
  refused(R"({"scenario": "wingrock", "parameters": [{"name": "seed", "grid": [1]}]})", "not an F-15 scenario");
  refused(R"({"scenario": "sim2", "parameters": []})", "non-empty array");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "seed", "grid": []}]})", "the grid is empty");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "seed", "uniform": [1, 2]}]})", "give it a grid");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "truth.damping_scale", "uniform": [2, 1]}]})", "a < b");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "seed", "grid": [1]}, {"name": "seed", "grid": [2]}]})", "twice");
  refused(R"({"scenario": "claims", "parameters": [{"name": "adaptation", "grid": [0]}]})", "fixed by each");
  CHECK_THROWS_WITH(sim::parse_sweep(R"({"scenario": "sim2", "parameters": [{"name": "controller.roll_q", "grid": [0]}]})", "b"),
                    Catch::Contains("is not in (0, 1000]"));
  CHECK_THROWS_WITH(sim::parse_shard("2/2"), Catch::Contains("K/N"));
  CHECK(sim::parse_shard("1/4") == std::pair{1, 4});
}

// [utest->dsn~sweep-runs~1]
TEST_CASE("sweep: the output is byte-identical for any thread count, resumes, and merged shards are the unsharded bytes") {
  sim::SweepSpec spec = sim::parse_sweep(kSmall, "small.json");
  const fs::path d = fresh_dir("bytes");
  auto run = [&](const std::string& prefix, int threads, int shard, int count) {
    sim::SweepRunOptions o;
    o.threads = threads;
    o.shard = shard;
    o.shard_count = count;
    o.out_prefix = (d / prefix).string();
    return sim::run_sweep(spec, o);
  };
  // Each case flies the whole 20 s of sim2 (the duration is not a parameter), with one RK4 step a frame.
  const sim::SweepRunSummary one = run("one", 1, 0, 1);
  CHECK(one.run == 4);
  CHECK(one.failed == 0);
  run("two", 2, 0, 1);
  CHECK(slurp(d / "one.csv") == slurp(d / "two.csv"));
  CHECK(slurp(d / "one.jsonl") == slurp(d / "two.jsonl"));
  // Resume: cut the file after the header and one row plus half a row; the rerun appends the rest.
  const std::string full = slurp(d / "one.csv");
  const std::size_t second_row = full.find('\n', full.find('\n') + 1) + 1;
  std::ofstream(d / "two.csv", std::ios::binary | std::ios::trunc) << full.substr(0, second_row + 5);
  const sim::SweepRunSummary resumed = run("two", 2, 0, 1);
  CHECK(resumed.skipped == 1);
  CHECK(resumed.run == 3);
  CHECK(slurp(d / "two.csv") == full);
  CHECK(slurp(d / "two.jsonl") == slurp(d / "one.jsonl"));
  // Shards 0/3, 1/3, 2/3, merged.
  for (int k = 0; k < 3; ++k) run("part.shard-" + std::to_string(k), 1, k, 3);
  sim::merge_sweep({(d / "part.shard-2").string(), (d / "part.shard-0").string(), (d / "part.shard-1").string()},
                   (d / "merged").string());
  CHECK(slurp(d / "merged.csv") == full);
  CHECK(slurp(d / "merged.jsonl") == slurp(d / "one.jsonl"));
  CHECK_THROWS_WITH(sim::merge_sweep({(d / "part.shard-0").string(), (d / "part.shard-1").string()}, (d / "m2").string()),
                    Catch::Contains("case 2 is in no shard"));
  CHECK_THROWS_WITH(sim::merge_sweep({(d / "part.shard-0").string(), (d / "part.shard-0").string()}, (d / "m3").string()),
                    Catch::Contains("is in two shards"));
  // A row per case with its parameters and the summary's metrics.
  const std::string header = full.substr(0, full.find('\n'));
  CHECK(header.rfind("case,status,controller.roll_q,truth.damping_scale,plant_substeps,alpha_max_deg", 0) == 0);
  CHECK(header.find("departed,sup_E_norm,sup_Etilde_norm,error") != std::string::npos);
  fs::remove_all(d);
}

// [utest->dsn~sweep-runs~1]
TEST_CASE("sweep: a case whose run fails is a row with its error, not a lost sweep") {
  // k_obs just above 1 is inside the parameter's range, but the design refuses it: A - F C is not
  // Hurwitz (dsn~eq35-observer-error-matrix~1). The case is a row with status error.
  const sim::SweepSpec spec = sim::parse_sweep(
      R"({"scenario": "sim2", "parameters": [{"name": "controller.observer_speed", "grid": [1.0000001, 40]}]})", "f.json");
  const sim::SweepCaseResult r = sim::run_sweep_case(spec, 0);
  CHECK(r.status == "error");
  CHECK_THAT(r.error, Catch::Contains("not Hurwitz"));
  CHECK(std::isnan(r.metrics[0]));
  const std::string row = sim::sweep_csv_row(spec, r);
  CHECK(row.rfind("0,error,1.0000001,nan,", 0) == 0);
  CHECK(sim::sweep_json_line(spec, r).find("\"alpha_max_deg\":null") != std::string::npos);
  // A message with a comma and quotes stays one CSV field.
  sim::SweepCaseResult quoted = r;
  quoted.error = "stopped at t = 1 s, \"here\"";
  CHECK(sim::sweep_csv_row(spec, quoted).find(",\"stopped at t = 1 s, \"\"here\"\"\"") != std::string::npos);
}

// [utest->dsn~sweep-runs~1]
TEST_CASE("sweep plot: the heat map script has one cell per row, departures and failures marked") {
  const std::string csv = andi::read_text_file(ANDI_SWEEP_PLOT_CSV);
  const std::string g = sim::sweep_heat_map_script(csv, "p.csv", "adaptation", "sim1.doublet_rate_deg_s",
                                                   "max_abs_beta_deg", {});
  CHECK_THAT(g, Catch::Contains("set xtics (\"0\" 0, \"1\" 1)") && Catch::Contains("set ytics (\"4\" 0, \"6\" 1)"));
  // Cells: (x index, y index, value); the failed case has no value, only its mark.
  CHECK_THAT(g, Catch::Contains("$cells << EOD\n0 0 0.7\n0 1 68\n1 0 0.9\nEOD"));
  CHECK_THAT(g, Catch::Contains("$marks << EOD\n0 1 D\n1 1 E\n"));
  // Filtered to one design.
  const std::string one = sim::sweep_heat_map_script(csv, "p.csv", "adaptation", "sim1.doublet_rate_deg_s",
                                                     "max_abs_beta_deg", {{"adaptation", 1.0}});
  CHECK_THAT(one, Catch::Contains("$cells << EOD\n0 0 0.9\nEOD"));
  CHECK_THROWS_WITH(sim::sweep_heat_map_script(csv, "p.csv", "seed", "adaptation", "max_abs_beta_deg", {}),
                    Catch::Contains("no column 'seed'"));
  CHECK_THROWS_WITH(sim::sweep_heat_map_script(csv, "p.csv", "adaptation", "adaptation", "max_abs_beta_deg", {}),
                    Catch::Contains("several rows at adaptation = 0"));
  CHECK_THROWS_WITH(sim::sweep_heat_map_script(csv, "p.csv", "adaptation", "sim1.doublet_rate_deg_s", "max_abs_beta_deg",
                                               {{"adaptation", 3.0}}),
                    Catch::Contains("no row matches"));
}
