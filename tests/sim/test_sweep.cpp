#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <tuple>

#include "andi/core/error.hpp"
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
      R"({"scenario": "sim2", "parameters": [{"name": "truth.damping_scale", "normal": [1, 0.1]}], "samples": 4000})",
      "n");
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
  refused(R"({"scenario": "sim2", "parameters": [{"name": "seed", "grid": [1]}, {"name": "seed", "grid": [2]}]})",
          "twice");
  refused(R"({"scenario": "claims", "parameters": [{"name": "adaptation", "grid": [0]}]})", "fixed by each");
  CHECK_THROWS_WITH(
      sim::parse_sweep(R"({"scenario": "sim2", "parameters": [{"name": "controller.roll_q", "grid": [0]}]})", "b"),
      Catch::Contains("is not in (0, 1000]"));
  CHECK_THROWS_WITH(sim::parse_shard("2/2"), Catch::Contains("K/N"));
  CHECK(sim::parse_shard("1/4") == std::pair{1, 4});
}

// [utest->dsn~sweep-runs~1]
TEST_CASE(
    "sweep: the output is byte-identical for any thread count, resumes, and merged shards are the unsharded bytes") {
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
  CHECK_THROWS_WITH(
      sim::merge_sweep({(d / "part.shard-0").string(), (d / "part.shard-1").string()}, (d / "m2").string()),
      Catch::Contains("case 2 is in no shard"));
  CHECK_THROWS_WITH(
      sim::merge_sweep({(d / "part.shard-0").string(), (d / "part.shard-0").string()}, (d / "m3").string()),
      Catch::Contains("is in two shards"));
  // A row per case with its parameters and the summary's metrics.
  const std::string header = full.substr(0, full.find('\n'));
  CHECK(header.rfind("case,status,controller.roll_q,truth.damping_scale,plant_substeps,alpha_max_deg", 0) == 0);
  CHECK(header.find("departed,sup_E_norm,sup_Etilde_norm,sup_Z_norm,error") != std::string::npos);
  fs::remove_all(d);
}

// [utest->dsn~sweep-runs~1]
TEST_CASE(
    "sweep: sup ||Z||_F reads the weights: exactly 0 when W0 = V0 = 0 stay frozen, positive once the networks adapt") {
  const sim::SweepSpec spec = sim::parse_sweep(
      R"({"scenario": "sim2", "parameters": [{"name": "adaptation", "grid": [0, 1]}, {"name": "plant_substeps", "grid": [1]}]})",
      "z.json");
  const std::vector<std::string> names = sim::sweep_metric_names("sim2");
  const auto z = static_cast<std::size_t>(std::find(names.begin(), names.end(), "sup_Z_norm") - names.begin());
  REQUIRE(z < names.size());
  const sim::SweepCaseResult frozen = sim::run_sweep_case(spec, 0), adapting = sim::run_sweep_case(spec, 1);
  REQUIRE(frozen.status == "ok");
  REQUIRE(adapting.status == "ok");
  CHECK(frozen.metrics[z] == 0.0);  // the calibrated W0 = 0 and V0 = 0 (dsn~eq13-initial-weights~1)
  CHECK(std::isfinite(adapting.metrics[z]));
  CHECK(adapting.metrics[z] > 0.0);
}

// [utest->dsn~sweep-runs~1]
TEST_CASE("sweep: a case whose run fails is a row with its error, not a lost sweep") {
  // k_obs just above 1 is inside the parameter's range, but the design refuses it: A - F C is not
  // Hurwitz (dsn~eq35-observer-error-matrix~1). The case is a row with status error.
  const sim::SweepSpec spec = sim::parse_sweep(
      R"({"scenario": "sim2", "parameters": [{"name": "controller.observer_speed", "grid": [1.0000001, 40]}]})",
      "f.json");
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
TEST_CASE("sweep plot: the heat map script has every cell of the grid, departures and failures marked") {
  const std::string csv = andi::read_text_file(ANDI_SWEEP_PLOT_CSV);
  const std::string g =
      sim::sweep_heat_map_script(csv, "p.csv", "adaptation", "sim1.doublet_rate_deg_s", "max_abs_beta_deg", {});
  CHECK_THAT(g, Catch::Contains("set xtics (\"0\" 0, \"1\" 1)") && Catch::Contains("set ytics (\"4\" 0, \"6\" 1)"));
  // Cells: (x index, y index, value), x by x; the failed case is NaN (blank), with its mark.
  CHECK_THAT(g, Catch::Contains("$cells << EOD\n0 0 0.7\n0 1 68\n1 0 0.9\n1 1 NaN\nEOD"));
  CHECK_THAT(g, Catch::Contains("$marks << EOD\n0 1 D\n1 1 E\n"));
  // Filtered to one design.
  const std::string one = sim::sweep_heat_map_script(csv, "p.csv", "adaptation", "sim1.doublet_rate_deg_s",
                                                     "max_abs_beta_deg", {{"adaptation", 1.0}});
  CHECK_THAT(one, Catch::Contains("$cells << EOD\n0 0 0.9\n0 1 NaN\nEOD"));
  CHECK_THROWS_WITH(sim::sweep_heat_map_script(csv, "p.csv", "seed", "adaptation", "max_abs_beta_deg", {}),
                    Catch::Contains("no column 'seed'"));
  CHECK_THROWS_WITH(sim::sweep_heat_map_script(csv, "p.csv", "adaptation", "adaptation", "max_abs_beta_deg", {}),
                    Catch::Contains("several rows at adaptation = 0"));
  CHECK_THROWS_WITH(sim::sweep_heat_map_script(csv, "p.csv", "adaptation", "sim1.doublet_rate_deg_s",
                                               "max_abs_beta_deg", {{"adaptation", 3.0}}),
                    Catch::Contains("no row matches"));
}

// [utest->dsn~sweep-runs~1]
TEST_CASE("sweep: every malformed key, parameter and distribution is refused as an Error naming it", "[sim][sweep]") {
  auto refused = [](const std::string& text, const std::string& why) {
    INFO(text);
    CHECK_THROWS_AS(sim::parse_sweep(text, "bad.json"), andi::Error);
    CHECK_THROWS_WITH(sim::parse_sweep(text, "bad.json"),
                      Catch::StartsWith("bad.json: ") && Catch::Contains(why) && Catch::Contains("(dsn~sweep-runs~1)"));
  };
  const std::string p = R"("parameters": [{"name": "truth.damping_scale", "grid": [1]}])";
  refused("{" + p + "}", "'scenario' must name a scenario");
  refused(R"({"scenario": 2, )" + p + "}", "'scenario' must name a scenario");
  for (const char* samples : {"0", "1000001", "1.5", "\"2\""}) {
    refused(std::string(R"({"scenario": "sim2", "samples": )") + samples + ", " + p + "}",
            "'samples' must be a whole number in [1, 1000000]");
  }
  for (const char* seed : {"-1", "1.5", "\"7\""}) {
    refused(std::string(R"({"scenario": "sim2", "seed": )") + seed + ", " + p + "}",
            "'seed' must be a whole number >= 0");
  }
  refused(R"({"scenario": "sim2"})", "'parameters' must be a non-empty array");
  refused(R"({"scenario": "sim2", "parameters": {"name": "seed"}})", "'parameters' must be a non-empty array");
  refused(R"({"scenario": "sim2", "parameters": [1]})", "each parameter needs a \"name\"");
  refused(R"({"scenario": "sim2", "parameters": [{"grid": [1]}]})", "each parameter needs a \"name\"");
  refused(R"({"scenario": "sim2", "parameters": [{"name": 3, "grid": [1]}]})", "each parameter needs a \"name\"");
  refused(R"({"scenario": "claims", "parameters": [{"name": "rss", "grid": [1]}]})", "'rss' is fixed by each");
  refused(R"({"scenario": "claims", "parameters": [{"name": "tvc", "grid": [1]}]})", "'tvc' is fixed by each");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "seed"}]})", "parameter 'seed' needs exactly one of grid");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "seed", "grid": [1], "uniform": [1, 2]}]})",
          "parameter 'seed' needs exactly one of grid");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "seed", "grid": [1], "x": 0}]})",
          "parameter 'seed' needs exactly one of grid");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "seed", "grid": 1}]})",
          "'seed': grid must be an array of numbers");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "seed", "grid": [1, "2"]}]})",
          "'seed': grid must be an array of numbers");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "truth.damping_scale", "normal": 1}]})",
          "'truth.damping_scale': a distribution must be an array of numbers");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "truth.damping_scale", "uniform": [1, 2, 3]}]})",
          "'truth.damping_scale': a distribution takes two numbers");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "truth.damping_scale", "uniform": [1, 1]}]})",
          "'truth.damping_scale': uniform needs a < b");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "truth.damping_scale", "normal": [1, 0]}]})",
          "'truth.damping_scale': normal needs sd > 0");
  refused(R"({"scenario": "sim2", "parameters": [{"name": "truth.damping_scale", "normal": [1, -0.1]}]})",
          "'truth.damping_scale': normal needs sd > 0");
  // The names themselves: an unknown scenario or parameter is refused by its own table, with the known names.
  CHECK_THROWS_AS(sim::parse_sweep(R"({"scenario": "sim9", )" + p + "}", "bad.json"), andi::Error);
  CHECK_THROWS_WITH(sim::parse_sweep(R"({"scenario": "sim9", )" + p + "}", "bad.json"),
                    Catch::Contains("unknown scenario 'sim9'"));
  CHECK_THROWS_AS(sim::parse_sweep(R"({"scenario": "sim2", "parameters": [{"name": "no.such", "grid": [1]}]})", "b"),
                  andi::Error);
  CHECK_THROWS_WITH(sim::parse_sweep(R"({"scenario": "sim2", "parameters": [{"name": "no.such", "grid": [1]}]})", "b"),
                    Catch::Contains("unknown parameter 'no.such'"));
  // A claims sweep: accepted, its metric columns are the claims' counts and one per claim.
  const sim::SweepSpec claims =
      sim::parse_sweep(R"({"scenario": "claims", "parameters": [{"name": "truth.damping_scale", "normal": [1, 0.1]}],
                           "samples": 3, "seed": 0})",
                       "c.json");
  CHECK(claims.seed == 0);
  CHECK(sim::sweep_case_count(claims) == 3);
  const std::vector<std::string> names = sim::sweep_metric_names("claims");
  REQUIRE(names.size() == 7 + 29);
  CHECK(names[0] == "claims_agree");
  CHECK(names[7] == "claim.sim1-trim-alpha");
}

// [utest->dsn~sweep-runs~1]
TEST_CASE("sweep: a shard that is not K/N with 0 <= K < N is refused with the text", "[sim][sweep]") {
  for (const char* bad : {"1", "a/2", "1/b", "1/2x", "1x/2", "-1/2", "0/0", "3/2", "/2", "1/", "99999999999/2"}) {
    INFO(bad);
    CHECK_THROWS_AS(sim::parse_shard(bad), andi::Error);
    CHECK_THROWS_WITH(sim::parse_shard(bad), Catch::Contains(std::string("shard '") + bad + "' is not K/N"));
  }
  CHECK(sim::parse_shard("0/1") == std::pair{0, 1});
}

// [utest->dsn~sweep-runs~1]
TEST_CASE("sweep: run options out of range, and an output that is not this sweep's, are refused before any case runs",
          "[sim][sweep]") {
  const sim::SweepSpec spec = sim::parse_sweep(kSmall, "small.json");
  const fs::path d = fresh_dir("refused");
  auto options = [&](int threads, int shard, int count) {
    sim::SweepRunOptions o;
    o.threads = threads;
    o.shard = shard;
    o.shard_count = count;
    o.out_prefix = (d / "out").string();
    return o;
  };
  for (const auto& [threads, shard, count] :
       {std::tuple{0, 0, 1}, std::tuple{1, 0, 0}, std::tuple{1, -1, 2}, std::tuple{1, 2, 2}}) {
    INFO(threads << " threads, shard " << shard << "/" << count);
    CHECK_THROWS_AS(sim::run_sweep(spec, options(threads, shard, count)), andi::Error);
    CHECK_THROWS_WITH(sim::run_sweep(spec, options(threads, shard, count)),
                      Catch::Contains("need threads >= 1 and 0 <= shard < shard count"));
  }
  sim::SweepRunOptions no_prefix = options(1, 0, 1);
  no_prefix.out_prefix.clear();
  CHECK_THROWS_WITH(sim::run_sweep(spec, no_prefix), Catch::Contains("no output prefix"));
  CHECK_FALSE(fs::exists(d / "out.csv"));  // nothing written by the refused runs
  sim::SweepRunOptions unwritable = options(1, 0, 1);
  unwritable.out_prefix = (d / "no-such-dir" / "out").string();
  CHECK_THROWS_AS(sim::run_sweep(spec, unwritable), andi::Error);
  CHECK_THROWS_WITH(sim::run_sweep(spec, unwritable), Catch::Contains(unwritable.out_prefix + ".csv: cannot write"));

  const std::string csv = (d / "out.csv").string();
  const std::string header = sim::sweep_csv_header(spec);
  auto existing = [&](const std::string& text) {
    std::ofstream(csv, std::ios::binary | std::ios::trunc) << text;
    std::ofstream((d / "out.jsonl").string(), std::ios::binary | std::ios::trunc) << "";
  };
  auto refused = [&](const std::string& text, const std::string& why) {
    existing(text);
    CHECK_THROWS_AS(sim::run_sweep(spec, options(1, 0, 1)), andi::Error);
    existing(text);
    CHECK_THROWS_WITH(sim::run_sweep(spec, options(1, 0, 1)), Catch::StartsWith(csv) && Catch::Contains(why));
    CHECK(slurp(csv) == text);  // left as found
  };
  refused("", "exists with another header");
  refused("case,status\n", "exists with another header");
  refused(header + "\n0\n1\n2\n3\n4\n", "more rows than the shard has cases");
  refused(header + "\n0,ok\n2,ok\n", "row 3 is not case 1");
  refused(header + "\nx,ok\n", "the row 'x,ok' does not start with a case index");
  refused(header + "\n-1,ok\n", "the row '-1,ok' does not start with a case index");
  // Shard 1/2 has the cases 1 and 3: a file of both is complete, and the rerun flies nothing.
  const std::string done = header + "\n1,ok\n3,ok\n";
  std::ofstream(csv, std::ios::binary | std::ios::trunc) << done;
  std::ofstream((d / "out.jsonl").string(), std::ios::binary | std::ios::trunc) << "{\"case\":1}\n{\"case\":3}\n";
  long long progress_calls = 0;
  sim::SweepRunOptions resume = options(2, 1, 2);
  resume.on_progress = [&](long long, long long) { ++progress_calls; };
  const sim::SweepRunSummary s = sim::run_sweep(spec, resume);
  CHECK(s.total == 4);
  CHECK(s.skipped == 2);
  CHECK(s.run == 0);
  CHECK(s.failed == 0);
  CHECK(progress_calls == 0);
  CHECK(slurp(csv) == done);
  CHECK(slurp(d / "out.jsonl") == "{\"case\":1}\n{\"case\":3}\n");
  fs::remove_all(d);
}

// [utest->dsn~sweep-runs~1]
TEST_CASE(
    "sweep merge: no shards, a missing or empty file, another header or unequal row counts are refused with the "
    "file",
    "[sim][sweep]") {
  const fs::path d = fresh_dir("merge");
  auto write = [&](const std::string& name, const std::string& csv, const std::string& jsonl) {
    std::ofstream((d / (name + ".csv")).string(), std::ios::binary | std::ios::trunc) << csv;
    std::ofstream((d / (name + ".jsonl")).string(), std::ios::binary | std::ios::trunc) << jsonl;
    return (d / name).string();
  };
  const std::string out = (d / "merged").string();
  CHECK_THROWS_AS(sim::merge_sweep({}, out), andi::Error);
  CHECK_THROWS_WITH(sim::merge_sweep({}, out), Catch::Contains("no shard outputs given"));
  const std::string a = write("a", "case,status,x\n0,ok,1\n", "{\"case\":0}\n");
  const std::string missing = (d / "missing").string();
  CHECK_THROWS_WITH(sim::merge_sweep({a, missing}, out), Catch::Contains(missing + ".csv: no such file"));
  const std::string empty = write("empty", "", "");
  CHECK_THROWS_WITH(sim::merge_sweep({empty}, out), Catch::Contains(empty + ".csv: empty"));
  const std::string other = write("other", "case,status,y\n1,ok,2\n", "{\"case\":1}\n");
  CHECK_THROWS_WITH(sim::merge_sweep({a, other}, out),
                    Catch::Contains(other + ".csv: its header differs from " + a + ".csv's"));
  const std::string short_jsonl = write("short", "case,status,x\n1,ok,2\n", "");
  CHECK_THROWS_WITH(sim::merge_sweep({a, short_jsonl}, out),
                    Catch::Contains(short_jsonl + ".jsonl: not as many rows as " + short_jsonl + ".csv"));
  const std::string bad_index = write("bad", "case,status,x\nz,ok,2\n", "{}\n");
  CHECK_THROWS_WITH(sim::merge_sweep({a, bad_index}, out),
                    Catch::Contains("the row 'z,ok,2' does not start with a case index"));
  CHECK_FALSE(fs::exists(out + ".csv"));
  // Two good shards merge in index order.
  const std::string b = write("b", "case,status,x\n1,ok,2\n", "{\"case\":1}\n");
  sim::merge_sweep({b, a}, out);
  CHECK(slurp(out + ".csv") == "case,status,x\n0,ok,1\n1,ok,2\n");
  CHECK(slurp(out + ".jsonl") == "{\"case\":0}\n{\"case\":1}\n");
  fs::remove_all(d);
}

// [utest->dsn~sweep-runs~1]
TEST_CASE(
    "sweep plot: an empty file and a row of the wrong width are refused, without a departed column nothing is "
    "marked D, and quoted fields are read whole",
    "[sim][sweep]") {
  CHECK_THROWS_AS(sim::sweep_heat_map_script("", "e.csv", "a", "b", "m", {}), andi::Error);
  CHECK_THROWS_WITH(sim::sweep_heat_map_script("", "e.csv", "a", "b", "m", {}), Catch::Contains("e.csv: empty"));
  CHECK_THROWS_WITH(sim::sweep_heat_map_script("case,status,a,b,m,error\n0,ok,1,2\n", "w.csv", "a", "b", "m", {}),
                    Catch::Contains("w.csv: a row has 4 fields, the header 6"));
  CHECK_THROWS_WITH(sim::sweep_heat_map_script("case,status,a,b,m,error\n", "n.csv", "a", "b", "q", {}),
                    Catch::Contains("n.csv: no column 'q' (columns: a, b, m)"));
  CHECK_THROWS_WITH(sim::sweep_heat_map_script("case,status,a,b,m,error\n", "n.csv", "a", "b", "m", {{"zz", 1.0}}),
                    Catch::Contains("no column 'zz'"));
  CHECK_THROWS_WITH(sim::sweep_heat_map_script("case,status,a,b,m,error\n", "n.csv", "a", "b", "m", {}),
                    Catch::Contains("n.csv: no row matches the --where filters"));
  const std::string csv =
      "case,status,a,b,m,error\n"
      "0,ok,1,2,0.5,\n"
      "\n"
      "1,error,2,2,nan,\"a, \"\"quoted\"\" message\"\n";
  const std::string g = sim::sweep_heat_map_script(csv, "q.csv", "a", "b", "m", {});
  CHECK_THAT(g, Catch::Contains("$cells << EOD\n0 0 0.5\n1 0 NaN\nEOD\n$marks << EOD\n1 0 E\n0 0 \"\"\nEOD"));
  CHECK_THAT(g, Catch::Contains("set title \"m (q.csv)\\n"));
  const std::string filtered = sim::sweep_heat_map_script(csv, "q.csv", "a", "b", "m", {{"b", 2.0}});
  CHECK_THAT(filtered, Catch::Contains("set title \"m (q.csv; b = 2)\\n"));
  // Two filters, the first one failing for a row; an ok row without a finite value is blank, without a mark.
  const std::string nan_ok = csv + "2,ok,3,2,nan,\n3,ok,3,4,1,\n";
  const std::string both = sim::sweep_heat_map_script(nan_ok, "q.csv", "a", "b", "m", {{"b", 2.0}, {"a", 3.0}});
  CHECK_THAT(both, Catch::Contains("set title \"m (q.csv; b = 2, a = 3)\\n"));
  CHECK_THAT(both, Catch::Contains("$cells << EOD\n0 0 NaN\nEOD\n$marks << EOD\n0 0 \"\"\nEOD"));
  // A grid with holes anywhere, the first cell included (a bound that does not exist there): the
  // whole grid, row-less pairs as NaN too.
  const std::string holes =
      "case,status,a,b,m,error\n"
      "0,ok,1,1,nan,\n1,ok,1,2,2,\n2,ok,2,1,3,\n3,ok,3,2,4,\n";
  CHECK_THAT(sim::sweep_heat_map_script(holes, "h.csv", "a", "b", "m", {}),
             Catch::Contains("$cells << EOD\n0 0 NaN\n0 1 2\n1 0 3\n1 1 NaN\n2 0 NaN\n2 1 4\nEOD"));
}

// [utest->dsn~sweep-runs~1]
TEST_CASE(
    "sweep: an error message with a line break stays on its CSV row, and a claims case whose runs all fail "
    "counts every claim not comparable",
    "[sim][sweep]") {
  const sim::SweepSpec spec = sim::parse_sweep(kSmall, "small.json");
  sim::SweepCaseResult r;
  r.index = 3;
  r.values = {1.0, 2.0, 3.0};
  r.metrics.assign(sim::sweep_metric_names("sim2").size(), 0.5);
  r.error = "line one\nline two\rend";
  const std::string row = sim::sweep_csv_row(spec, r);
  CHECK(row.find('\n') == std::string::npos);
  CHECK(row.find('\r') == std::string::npos);
  CHECK_THAT(row, Catch::EndsWith(",\"line one line two end\""));
  CHECK_THAT(sim::sweep_json_line(spec, r), Catch::EndsWith("\"error\":\"line one\\nline two\\rend\"}"));

  // k_obs just above 1: every one of the six runs is refused by the design before it flies.
  const sim::SweepSpec claims = sim::parse_sweep(
      R"({"scenario": "claims", "parameters": [{"name": "controller.observer_speed", "grid": [1.0000001]}]})",
      "c.json");
  CHECK(sim::sweep_case_count(claims) == 1);  // a grid alone: no draws
  const sim::SweepCaseResult c = sim::run_sweep_case(claims, 0);
  CHECK(c.status == "ok");
  REQUIRE(c.metrics.size() == 7 + 29);
  CHECK(c.metrics[0] == 0.0);   // agree
  CHECK(c.metrics[1] == 0.0);   // training
  CHECK(c.metrics[2] == 0.0);   // held out
  CHECK(c.metrics[3] == 29.0);  // not comparable
  for (std::size_t i = 4; i < c.metrics.size(); ++i) CHECK(std::isnan(c.metrics[i]));
}
