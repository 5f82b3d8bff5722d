#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "andi/core/text_file.hpp"
#include "andi/trace/tag_scanner.hpp"
#include "trace/fixture.hpp"

using namespace andi::trace;
using andi::trace::testing::fixture;

// The texts scanned here are fixture files: a tag written into this source file would be
// found by the checker on the real tree.

// [utest->req~trace-tag-syntax~1]
TEST_CASE("short and long OpenFastTrace tags are found with their lines, subscripts are not tags", "[trace][tags]") {
  const auto text = andi::read_text_file(fixture("clean/src/plant.cpp"));
  const auto scan = scan_tags_text(text, "src/plant.cpp");
  CHECK(scan.defects.empty());
  REQUIRE(scan.tags.size() == 2);
  CHECK(scan.tags[0].coverage_type == "impl");
  CHECK(scan.tags[0].target.str() == "req~eq1~1");
  CHECK(scan.tags[0].where.str() == "src/plant.cpp:1");
  CHECK(scan.tags[1].coverage_type == "impl");
  CHECK(scan.tags[1].target.str() == "dsn~eq1-choice~1");
  CHECK(scan.tags[1].where.str() == "src/plant.cpp:5");
}

// [utest->req~trace-tag-syntax~1]
// [utest->req~trace-checks~1]
TEST_CASE("malformed tags are reported with their line and a message naming the problem", "[trace][tags]") {
  const auto text = andi::read_text_file(fixture("malformed-tag/tests/a_test.cpp"));
  const auto scan = scan_tags_text(text, "tests/a_test.cpp");
  REQUIRE(scan.defects.size() == 4);
  CHECK(scan.defects[0].where.line == 1);
  CHECK_THAT(scan.defects[0].message, Catch::Contains("malformed coverage tag"));
  CHECK(scan.defects[1].where.line == 2);
  CHECK_THAT(scan.defects[1].message, Catch::Contains("no closing bracket"));
  CHECK(scan.defects[2].where.line == 3);
  CHECK_THAT(scan.defects[2].message, Catch::Contains("unknown coverage type 'unittest'"));
  CHECK(scan.defects[3].where.line == 4);
  CHECK_THAT(scan.defects[3].message, Catch::Contains("malformed coverage tag"));
  for (const auto& d : scan.defects) CHECK(d.kind == DefectKind::malformed_tag);
  REQUIRE(scan.tags.size() == 1);
  CHECK(scan.tags[0].where.line == 5);
}

// [utest->req~trace-tag-syntax~1]
TEST_CASE("a tag is found at its line whatever surrounds it", "[trace][tags][property]") {
  rc::prop("scan finds exactly the tag written", [] {
    const auto type = *rc::gen::elementOf(coverage_types());
    const ItemId target{*rc::gen::element<std::string>("req", "dsn"),
                        *rc::gen::element<std::string>("eq13", "eqA5", "sim-setup", "eq65-moment-margins"),
                        *rc::gen::inRange(1, 99)};
    const auto blank_lines = *rc::gen::inRange(0, 50);
    const auto filler = *rc::gen::container<std::string>(rc::gen::elementOf(std::string("abc xyz(){};=+*/<>")));
    const std::string text = std::string(static_cast<std::size_t>(blank_lines), '\n') + filler + " // " + "[" + type +
                             "->" + target.str() + "] " + filler + "\n";
    const auto scan = scan_tags_text(text, "f.cpp");
    RC_ASSERT(scan.defects.empty());
    RC_ASSERT(scan.tags.size() == 1u);
    RC_ASSERT(scan.tags[0].coverage_type == type);
    RC_ASSERT(scan.tags[0].target == target);
    RC_ASSERT(scan.tags[0].where.line == blank_lines + 1);
  });
}

// [utest->dsn~trace-ignore-marker~1]
TEST_CASE("a folder holding the marker file is not scanned and is listed as skipped", "[trace][tags]") {
  const auto tree = scan_tag_tree(fixture(".."), {"fixtures"});
  CHECK(tree.files_scanned == 0);
  CHECK(tree.found.tags.empty());
  CHECK(tree.skipped_dirs == std::vector<std::string>{"fixtures"});
}
