#include <catch2/catch.hpp>

#include "andi/core/error.hpp"
#include "andi/trace/checker.hpp"
#include "trace/fixture.hpp"

using namespace andi::trace;
using namespace andi::trace::testing;

// [utest->req~trace-checks~1]
// [utest->req~trace-index~1]
TEST_CASE("a clean tree has no defects, coverage is attributed per item and type", "[trace][checker]") {
  const auto report = trace_fixture("clean", "index.md");
  CHECK(defect_keys(report).empty());
  REQUIRE(report.items.size() == 4);
  CHECK(report.files_scanned == 2);
  CHECK(report.tag_count == 3);
  const ItemReport& eq1 = report.items[0];
  CHECK(eq1.item.id.str() == "req~eq1~1");
  REQUIRE(eq1.coverage.at("impl").size() == 1);
  CHECK(eq1.coverage.at("impl")[0].str() == "src/plant.cpp:1");
  CHECK(eq1.coverage.at("utest")[0].str() == "tests/plant_test.cpp:1");
  CHECK(eq1.missing.empty());
  const ItemReport& eq2 = report.items[1];
  CHECK(eq2.item.draft);
  CHECK(eq2.missing == std::vector<std::string>{"impl", "utest"});  // reported, not a defect
}

// [utest->req~trace-checks~1]
TEST_CASE("a duplicate ID is a defect naming both places, also across revisions", "[trace][checker]") {
  const auto report = trace_fixture("duplicate-id");
  REQUIRE(defect_keys(report) == std::vector<std::string>{"duplicate-id spec/b.md:4"});
  CHECK_THAT(report.defects[0].message, Catch::Contains("first defined at spec/a.md:2"));
}

// [utest->req~trace-checks~1]
TEST_CASE("a tag that points at no item, or at another revision, is a defect", "[trace][checker]") {
  const auto report = trace_fixture("dangling-tag");
  REQUIRE(defect_keys(report) == std::vector<std::string>{"dangling-tag src/a.cpp:2", "dangling-tag src/a.cpp:3"});
  CHECK_THAT(report.defects[0].message, Catch::Contains("'impl->req~eq9~1' points at no item"));
  CHECK_THAT(report.defects[1].message, Catch::Contains("points at revision 2, but the item is 'req~eq1~1'"));
}

// [utest->req~trace-checks~1]
TEST_CASE("malformed tags in the tree fail the check", "[trace][checker]") {
  const auto report = trace_fixture("malformed-tag");
  CHECK(defect_keys(report) ==
        std::vector<std::string>{"malformed-tag tests/a_test.cpp:1", "malformed-tag tests/a_test.cpp:2",
                                 "malformed-tag tests/a_test.cpp:3", "malformed-tag tests/a_test.cpp:4"});
}

// [utest->req~trace-checks~1]
TEST_CASE("an approved item whose Needs are not all covered is a defect", "[trace][checker]") {
  const auto report = trace_fixture("unmet-needs");
  REQUIRE(defect_keys(report) == std::vector<std::string>{"unmet-needs spec/a.md:2"});
  CHECK_THAT(report.defects[0].message, Catch::Contains("is not draft but has no utest coverage"));
}

// [utest->req~trace-checks~1]
TEST_CASE("coverage of a type the item does not need is a defect", "[trace][checker]") {
  const auto report = trace_fixture("unwanted-coverage");
  REQUIRE(defect_keys(report) == std::vector<std::string>{"unwanted-coverage proofs_checks/a.cpp:1",
                                                          "unwanted-coverage proofs_checks/a.cpp:2"});
  CHECK_THAT(report.defects[0].message, Catch::Contains("needs only impl"));
  CHECK_THAT(report.defects[1].message, Catch::Contains("needs no coverage"));
}

// [utest->req~trace-checks~1]
TEST_CASE("dangling Depends, orphan design items and items without Needs or Rationale", "[trace][checker]") {
  const auto report = trace_fixture("links");
  CHECK(defect_keys(report) == std::vector<std::string>{"dangling-depends spec/a.md:2", "orphan-design spec/a.md:18",
                                                        "missing-rationale spec/a.md:24"});
  const Defect* dangling = find_defect(report, DefectKind::dangling_depends, 2);
  REQUIRE(dangling);
  CHECK_THAT(dangling->message, Catch::Contains("'dsn~nowhere~1'"));
}

// [utest->req~trace-checks~1]
TEST_CASE("malformed spec lines and an item without its own heading are defects", "[trace][checker]") {
  const auto report = trace_fixture("malformed-item");
  CHECK(defect_keys(report) == std::vector<std::string>{"malformed-item spec/a.md:2", "unmet-needs spec/a.md:5",
                                                        "malformed-item spec/a.md:7", "malformed-item spec/a.md:8",
                                                        "malformed-item spec/a.md:11", "malformed-item spec/a.md:19"});
  const Defect* no_heading = find_defect(report, DefectKind::malformed_item, 19);
  REQUIRE(no_heading);
  CHECK_THAT(no_heading->message, Catch::Contains("has no heading of its own"));
}

// [utest->req~trace-index~1]
TEST_CASE("an index ID without a req item is a defect", "[trace][checker][index]") {
  const auto report = trace_fixture("index-missing", "index.md");
  REQUIRE(defect_keys(report) == std::vector<std::string>{"index-id-missing index.md:0"});
  CHECK_THAT(report.defects[0].message, Catch::Contains("'eq2' has no spec item 'req~eq2~1'"));
}

// [utest->req~trace-checks~1]
TEST_CASE("a root without spec/ is refused with a message", "[trace][checker]") {
  CHECK_THROWS_WITH(trace_tree({fixture("clean/src"), std::nullopt}), Catch::Contains("no spec/ folder"));
}

// [utest->req~trace-index~1]
TEST_CASE("default_trace_options takes spec/index/equation-index.md when the tree has one, else no index",
          "[trace][checker][index]") {
  CHECK_FALSE(default_trace_options(fixture("clean")).index);
  const std::filesystem::path repository =
      std::filesystem::path(ANDI_TRACE_FIXTURES).parent_path().parent_path().parent_path();
  const TraceOptions options = default_trace_options(repository);
  CHECK(options.root == repository);
  REQUIRE(options.index);
  CHECK(*options.index == std::filesystem::path("spec/index/equation-index.md"));
}
