#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include "andi/core/error.hpp"
#include "andi/core/text_file.hpp"
#include "andi/sim/golden_check.hpp"

namespace fs = std::filesystem;
namespace sim = andi::sim;

namespace {

const fs::path kGoldenDir = fs::path(ANDI_GOLDEN_VECTORS).parent_path();

// A folder holding a copy of the wingrock golden pair, its metadata replaced by `metadata` when
// given and its approved log cut to the first `rows` data rows when rows > 0.
fs::path golden_copy(const std::string& name, const std::string& metadata, int rows) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string log = andi::read_text_file(kGoldenDir / "wingrock.approved.csv");
  if (rows > 0) {
    std::size_t end = 0;
    for (int line = 0; line <= rows; ++line) end = log.find('\n', end) + 1;
    log.resize(end);
  }
  andi::write_text_file_atomically(dir / "wingrock.approved.csv", log);
  andi::write_text_file_atomically(dir / "wingrock.json",
                                   metadata.empty() ? andi::read_text_file(kGoldenDir / "wingrock.json") : metadata);
  return dir;
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

// [itest->req~golden-files~1]
TEST_CASE("golden check: the wing-rock case flown again lies within its golden file's tubes", "[sim][golden]") {
  const sim::GoldenCheck g = sim::check_golden_case(sim::scenario("wingrock"), kGoldenDir);
  CHECK(g.comparison.within());
  CHECK_FALSE(g.check_until_s);
  CHECK(g.approved_end_s == Approx(40.0).margin(1e-9));  // the run's 40 s, the last logged time
  CHECK(lines(g.received_csv) == lines(andi::read_text_file(kGoldenDir / "wingrock.approved.csv")));
  CHECK_THAT(g.report(), Catch::Contains("wingrock.approved.csv"));
}

// [itest->req~golden-files~1]
// [itest->dsn~golden-check-until~1]
TEST_CASE("golden check: check_until_s flies and compares only up to that time, and says so", "[sim][golden]") {
  const fs::path dir = golden_copy(
      "andi-golden-check-until",
      R"({"tolerances": {"default": {"atol": 1e-12, "rtol": 1e-7}}, "check_until_s": 1.0, "check_until_reason": "test"})",
      0);
  const sim::GoldenCheck g = sim::check_golden_case(sim::scenario("wingrock"), dir);
  REQUIRE(g.check_until_s);
  CHECK(*g.check_until_s == 1.0);
  CHECK(g.comparison.within());
  CHECK_THAT(g.report(), Catch::StartsWith("wingrock: checked up to t = 1 s of 40 s (check_until_s: test)\n"));
}

// [itest->req~golden-files~1]
TEST_CASE("golden check: an approved log of another length is outside, and the new run's log is kept",
          "[sim][golden]") {
  const fs::path dir = golden_copy("andi-golden-check-short", "", 3);
  const sim::GoldenCheck g = sim::check_golden_case(sim::scenario("wingrock"), dir);
  CHECK_FALSE(g.comparison.within());
  CHECK(lines(g.received_csv) == 4002);  // header and 4001 frames of 10 ms over 40 s, not the 3 rows kept
}

// [itest->req~golden-files~1]
TEST_CASE("golden check: metadata without tolerances is refused, naming the file", "[sim][golden]") {
  const fs::path dir = golden_copy("andi-golden-check-no-tolerances", "{\"case\": \"wingrock\"}", 0);
  CHECK_THROWS_AS(sim::read_golden_metadata(dir / "wingrock.json"), andi::Error);
  CHECK_THROWS_WITH(sim::check_golden_case(sim::scenario("wingrock"), dir),
                    Catch::Contains("wingrock.json") && Catch::Contains("no \"tolerances\" entry"));
}
