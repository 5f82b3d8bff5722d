#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "andi/core/error.hpp"
#include "andi/core/text_file.hpp"
#include "andi/oracle/golden.hpp"

using namespace andi;
namespace fs = std::filesystem;

#ifndef ANDI_GOLDEN_VECTORS
#error "ANDI_GOLDEN_VECTORS (the source tree's golden/vectors) must be defined by the build"
#endif

namespace {

// A scratch folder of its own, emptied first.
fs::path golden_scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("andi-test-golden-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

// [utest->req~cli-compare~1]
TEST_CASE(
    "golden tolerances: a golden file brings its case's own, any other log none, and metadata without them "
    "is refused naming the file",
    "[oracle][golden]") {
  const fs::path golden = fs::path(ANDI_GOLDEN_VECTORS).parent_path();
  const oracle::AppliedTolerances wing_rock =
      oracle::default_compare_tolerances((golden / "wingrock.approved.csv").string());
  CHECK(wing_rock.golden);
  CHECK(wing_rock.applied == "the golden case's own, from " + (golden / "wingrock.json").string());
  CHECK(wing_rock.tolerances.fallback.atol == 1e-12);  // golden/wingrock.json: default atol 1e-12, rtol 1e-7
  CHECK(wing_rock.tolerances.fallback.rtol == 1e-7);

  const fs::path dir = golden_scratch("defaults");
  for (const char* name : {"run.csv", "case.approved.csv", ".approved.csv"}) {
    INFO(name);  // no metadata beside these: exact
    write_file(dir / name, "t_s,x\n0,1\n");
    const oracle::AppliedTolerances none = oracle::default_compare_tolerances((dir / name).string());
    CHECK_FALSE(none.golden);
    CHECK(none.applied == "none given: exact comparison");
    CHECK(none.tolerances.fallback.atol == 0.0);
    CHECK(none.tolerances.fallback.rtol == 0.0);
    CHECK(none.tolerances.columns.empty());
  }
  write_file(dir / "case.json", "{\"command\": \"andi run case\"}\n");
  const std::string ref = (dir / "case.approved.csv").string();
  CHECK_THROWS_AS(oracle::default_compare_tolerances(ref), Error);
  CHECK_THROWS_WITH(oracle::default_compare_tolerances(ref),
                    "golden metadata '" + (dir / "case.json").string() + "': no \"tolerances\" entry");
  write_file(dir / "case.json", "{\"tolerances\": {\"default\": {\"atol\": -1}}}\n");
  CHECK_THROWS_WITH(oracle::default_compare_tolerances(ref), Catch::Contains("must be a number >= 0"));
  fs::remove_all(dir);
}

// [utest->req~golden-files~1]
TEST_CASE("golden case paths: the approved log, its metadata and the received log of a case sit side by side",
          "[oracle][golden]") {
  const oracle::GoldenCasePaths p = oracle::golden_case_paths(fs::path("golden"), "sim1");
  CHECK(p.approved == fs::path("golden") / "sim1.approved.csv");
  CHECK(p.metadata == fs::path("golden") / "sim1.json");
  CHECK(p.received == fs::path("golden") / "sim1.received.csv");
}

// [utest->dsn~golden-tolerances~1]
TEST_CASE("golden tolerances of a new file: atol 1e-12 and rtol 1e-7 for every column, no column of its own",
          "[oracle][golden]") {
  const oracle::Tolerances t = oracle::parse_tolerances(oracle::default_golden_tolerances().dump(), "default");
  CHECK(t.fallback.atol == 1e-12);
  CHECK(t.fallback.rtol == 1e-7);
  CHECK(t.columns.empty());
}

// [utest->req~golden-files~1]
// [utest->dsn~golden-tolerances~1]
TEST_CASE(
    "golden approval: bless keeps the old metadata's decided entries, gives a new file the default tolerances, "
    "and sets what the command line changes",
    "[oracle][golden]") {
  const nlohmann::json fresh = oracle::golden_approval(nlohmann::json::object(), {});
  CHECK(fresh == nlohmann::json{{"tolerances", oracle::default_golden_tolerances()}});

  const nlohmann::json old{{"tolerances", {{"default", {{"atol", 1e-9}, {"rtol", 0.0}}}}},
                           {"log_every_frames", 5},
                           {"check_until_s", 8.0},
                           {"check_until_reason", "departs after 8 s"},
                           {"shows", "the doublet"},
                           {"seed", 1},
                           {"generated_by", "andi 0.1"}};
  const nlohmann::json kept = oracle::golden_approval(old, {});
  CHECK(kept == nlohmann::json{{"tolerances", old["tolerances"]},
                               {"log_every_frames", 5},
                               {"check_until_s", 8.0},
                               {"check_until_reason", "departs after 8 s"},
                               {"shows", "the doublet"}});  // what bless derives (seed, version) is not kept
  const nlohmann::json changed = oracle::golden_approval(old, {.log_every_frames = 2, .check_until_s = 6.5});
  CHECK(changed["log_every_frames"] == 2);
  CHECK(changed["check_until_s"] == 6.5);
  CHECK(changed["tolerances"] == old["tolerances"]);
}

// [utest->dsn~golden-check-until~1]
TEST_CASE("golden check_until: a time after the run's end is refused naming the case, one at or before it passes",
          "[oracle][golden]") {
  CHECK_NOTHROW(oracle::require_check_until_within_run(nlohmann::json::object(), "sim1", 30.0));
  CHECK_NOTHROW(oracle::require_check_until_within_run({{"check_until_s", 30.0}}, "sim1", 30.0));
  CHECK_THROWS_AS(oracle::require_check_until_within_run({{"check_until_s", 31.0}}, "sim1", 30.0), Error);
  CHECK_THROWS_WITH(oracle::require_check_until_within_run({{"check_until_s", 31.5}}, "sim1", 30.0),
                    "golden bless sim1: check_until_s 31.5 s is after the end of the run");
}

namespace {

oracle::GoldenRunFacts sim1_facts(int log_every_frames) {
  return {.case_name = "sim1",
          .description = "the doublet",
          .generated_by = "andi 1.2.3",
          .frame_s = 0.01,
          .plant_substeps = 4,
          .duration_s = 30.0,
          .seed = 7,
          .log_every_frames = log_every_frames,
          .configuration = {{"controller.roll_q", 10}},
          .spec = {"req~sim-setup~1", "req~golden-files~1"}};
}

}  // namespace

// [utest->req~golden-files~1]
TEST_CASE(
    "golden metadata: the run's facts, the command that writes the same log, the spec items with the file's own "
    "choices and their itest tags, then the approval",
    "[oracle][golden]") {
  const nlohmann::json approval{{"tolerances", oracle::default_golden_tolerances()}};
  const nlohmann::json every_frame = oracle::golden_metadata(sim1_facts(1), approval);
  CHECK(every_frame["case"] == "sim1");
  CHECK(every_frame["description"] == "the doublet");
  CHECK(every_frame["command"] == "andi run sim1 --out sim1.approved.csv");
  CHECK(every_frame["generated_by"] == "andi 1.2.3");
  CHECK(every_frame["frame_s"] == 0.01);
  CHECK(every_frame["plant_substeps"] == 4);
  CHECK(every_frame["duration_s"] == 30.0);
  CHECK(every_frame["seed"] == 7);
  CHECK(every_frame["configuration"] == nlohmann::json{{"controller.roll_q", 10}});
  CHECK(every_frame["spec"] == nlohmann::json{"req~sim-setup~1", "req~golden-files~1"});
  const std::string open = std::string("[") + "itest->";  // split so the checker does not read it as a tag
  CHECK(every_frame["trace"] == open + "req~sim-setup~1] " + open + "req~golden-files~1]");
  CHECK(every_frame["tolerances"] == approval["tolerances"]);
  CHECK(every_frame.size() == 12);  // eleven facts and the one approval entry

  nlohmann::json decimated_until = approval;
  decimated_until["log_every_frames"] = 5;
  decimated_until["check_until_s"] = 8.0;
  const nlohmann::json m = oracle::golden_metadata(sim1_facts(5), decimated_until);
  CHECK(m["command"] == "andi run sim1 --log-every 5 --out sim1.approved.csv");
  CHECK(m["spec"] == nlohmann::json{"req~sim-setup~1", "req~golden-files~1", "dsn~golden-log-decimation~1",
                                    "dsn~golden-check-until~1"});
  CHECK(m["log_every_frames"] == 5);
  CHECK(m["check_until_s"] == 8.0);
}

// [utest->req~golden-files~1]
TEST_CASE("golden metadata changes: one line per entry that differs or is new, none for a new file",
          "[oracle][golden]") {
  const nlohmann::json m{{"seed", 1}, {"generated_by", "andi 1.1"}, {"shows", "x"}};
  CHECK(oracle::golden_metadata_changes(nlohmann::json::object(), m).empty());
  CHECK(oracle::golden_metadata_changes(m, m).empty());
  const nlohmann::json old{{"seed", 1}, {"generated_by", "andi 1.0"}};
  CHECK(oracle::golden_metadata_changes(old, m) ==
        "  metadata generated_by: \"andi 1.0\" -> \"andi 1.1\"\n  metadata shows: new, \"x\"\n");
}

// [utest->req~golden-files~1]
TEST_CASE("golden received log: written when the case is outside its tubes, an old one removed when it is within",
          "[oracle][golden]") {
  const fs::path dir = golden_scratch("received");
  const oracle::GoldenCasePaths p = oracle::golden_case_paths(dir, "wingrock");
  CHECK(oracle::settle_received_log(p, false, "t_s,x\n0,2\n"));
  CHECK(read_text_file(p.received) == "t_s,x\n0,2\n");
  CHECK_FALSE(oracle::settle_received_log(p, true, "t_s,x\n0,1\n"));
  CHECK_FALSE(fs::exists(p.received));
  CHECK_FALSE(oracle::settle_received_log(p, true, "t_s,x\n0,1\n"));  // within and none there: nothing to do
  CHECK_FALSE(fs::exists(p.received));
  fs::remove_all(dir);
}

// [utest->req~golden-files~1]
TEST_CASE(
    "golden blessing: the new log against the approved one within the new metadata's tolerances, none for a "
    "new case, and the log and metadata written as one set",
    "[oracle][golden]") {
  const fs::path dir = golden_scratch("bless");
  const oracle::GoldenCasePaths p = oracle::golden_case_paths(dir, "wingrock");
  // Column x has range 1 in the approved log, so its tube is atol + rtol * 1 = 1e-12 + 1e-7.
  const nlohmann::json m{{"case", "wingrock"}, {"tolerances", oracle::default_golden_tolerances()}};
  const std::string approved = "t_s,x\n0,0\n1,1\n";
  CHECK_FALSE(oracle::compare_with_approved(p, approved, m).has_value());

  oracle::write_golden_case(p, approved, m);
  CHECK(read_text_file(p.approved) == approved);
  CHECK(read_text_file(p.metadata) == m.dump(2) + "\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
  CHECK(files == 2);  // no temporaries left

  const auto same = oracle::compare_with_approved(p, approved, m);
  REQUIRE(same.has_value());
  CHECK(same->within());
  const auto inside = oracle::compare_with_approved(p, "t_s,x\n0,0\n1,1.00000005\n", m);  // 5e-8 < 1e-7
  REQUIRE(inside.has_value());
  CHECK(inside->within());
  const auto outside = oracle::compare_with_approved(p, "t_s,x\n0,0\n1,1.0000002\n", m);  // 2e-7 > 1e-7
  REQUIRE(outside.has_value());
  CHECK_FALSE(outside->within());
  fs::remove_all(dir);
}
