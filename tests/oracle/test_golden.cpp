#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "andi/core/error.hpp"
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
TEST_CASE("golden tolerances: a golden file brings its case's own, any other log none, and metadata without them "
          "is refused naming the file",
          "[oracle][golden]") {
  const fs::path golden = fs::path(ANDI_GOLDEN_VECTORS).parent_path();
  const oracle::AppliedTolerances wing_rock = oracle::default_compare_tolerances((golden / "wingrock.approved.csv").string());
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
