#include <catch2/catch.hpp>

#include "andi/trace/spec_parser.hpp"

using namespace andi::trace;

// [utest->req~trace-spec-syntax~1]
TEST_CASE("a spec item carries title, Needs, Depends, Status and Rationale", "[trace][spec]") {
  const auto parsed = parse_spec_text(
      "# Section\n\n"
      "### eq13: weight laws\n"
      "`req~eq13~1`\n\n"
      "$$ x $$\n\n"
      "Depends:\n"
      "* dsn~eq13-observer-error~1\n"
      "- req~eq14~1\n\n"
      "Needs: impl, utest, proof\n"
      "Status: draft\n\n"
      "### eq14: Lyapunov\n"
      "`req~eq14~1`\n\n"
      "Rationale: none needed.\n",
      "spec/s.md");
  REQUIRE(parsed.defects.empty());
  REQUIRE(parsed.items.size() == 2);
  const SpecItem& a = parsed.items[0];
  CHECK(a.id.str() == "req~eq13~1");
  CHECK(a.title == "eq13: weight laws");
  CHECK(a.where.str() == "spec/s.md:4");
  CHECK(a.needs == std::vector<std::string>{"impl", "utest", "proof"});
  REQUIRE(a.depends.size() == 2);
  CHECK(a.depends[0].str() == "dsn~eq13-observer-error~1");
  CHECK(a.depends[1].str() == "req~eq14~1");
  CHECK(a.draft);
  CHECK(a.has_needs_line);
  const SpecItem& b = parsed.items[1];
  CHECK_FALSE(b.draft);
  CHECK_FALSE(b.has_needs_line);
  CHECK(b.has_rationale);
  CHECK(b.needs.empty());
}

// [utest->req~trace-spec-syntax~1]
TEST_CASE("an item ends at the next heading of its level, not at a sub-heading", "[trace][spec]") {
  const auto parsed = parse_spec_text(
      "## eq1: plant\n`req~eq1~1`\n\n#### Derivation\n\nNeeds: impl\n\n## eq2: next\n\nNeeds: utest\n", "s.md");
  REQUIRE(parsed.items.size() == 1);
  CHECK(parsed.items[0].needs == std::vector<std::string>{"impl"});
}

// [utest->req~trace-spec-syntax~1]
TEST_CASE("fenced code blocks hold no items", "[trace][spec]") {
  const auto parsed = parse_spec_text("### x\n```\n`req~fake~1`\nNeeds: impl\n```\n", "s.md");
  CHECK(parsed.items.empty());
  CHECK(parsed.defects.empty());
}

// [utest->req~trace-checks~1]
TEST_CASE("malformed item lines, Needs, Status and Depends are defects with their line", "[trace][spec]") {
  const auto parsed = parse_spec_text(
      "### a\n`req~a`\n\n"        // 2: no revision
      "### b\n`req~b~1`\n"        // 5
      "Needs: impl, tests\n"      // 6: unknown coverage type
      "Status: done\n"            // 7: unknown status
      "Depends:\n* nonsense\n\n"  // 9: bad entry
      "### c\n`feat~c~1`\n",      // 12: unknown artifact type
      "s.md");
  REQUIRE(parsed.defects.size() == 5);
  CHECK(parsed.defects[0].where.line == 2);
  CHECK_THAT(parsed.defects[0].message, Catch::Contains("not a valid item ID"));
  CHECK(parsed.defects[1].where.line == 6);
  CHECK_THAT(parsed.defects[1].message, Catch::Contains("unknown coverage type 'tests'"));
  CHECK(parsed.defects[2].where.line == 7);
  CHECK_THAT(parsed.defects[2].message, Catch::Contains("status 'done'"));
  CHECK(parsed.defects[3].where.line == 9);
  CHECK_THAT(parsed.defects[3].message, Catch::Contains("'nonsense'"));
  CHECK(parsed.defects[4].where.line == 12);
  CHECK_THAT(parsed.defects[4].message, Catch::Contains("artifact type 'feat'"));
  for (const auto& d : parsed.defects) CHECK(d.kind == DefectKind::malformed_item);
}

// [utest->req~trace-index~1]
TEST_CASE("the reference index lists table IDs with ranges expanded and suggested IDs", "[trace][index]") {
  const auto ids = read_index_ids(
      "| ID | content |\n|---|---|\n| eq1 | plant |\n| eq58 .. eq62 | stage 2 |\n"
      "| asm1 .. asm3 | assumptions |\n| eqA2 | proof |\n| sim-setup | setup |\n"
      "Text (suggested ID `nn-inputs`).\n");
  CHECK(ids == std::vector<std::string>{"asm1", "asm2", "asm3", "eq1", "eq58", "eq59", "eq60", "eq61", "eq62", "eqA2",
                                        "nn-inputs", "sim-setup"});
}

// [utest->req~trace-checks~1]
TEST_CASE("a second Needs: line of one item is a defect at its line, and the first one is kept", "[trace][spec]") {
  const auto parsed = parse_spec_text("### a\n`req~a~1`\nNeeds: impl\nNeeds: utest\n", "s.md");
  REQUIRE(parsed.defects.size() == 1);
  CHECK(parsed.defects[0].kind == DefectKind::malformed_item);
  CHECK(parsed.defects[0].where.line == 4);
  CHECK_THAT(parsed.defects[0].message, Catch::Contains("item 'req~a~1' has a second Needs: line"));
  REQUIRE(parsed.items.size() == 1);
  CHECK(parsed.items[0].needs == std::vector<std::string>{"impl"});
}

// [utest->req~trace-index~1]
TEST_CASE("the reference index keeps both ends of a range that is not one prefix with numbers", "[trace][index]") {
  // Different prefixes, or an end without a number: not expanded, but no ID is lost.
  const auto ids =
      read_index_ids("| ID | content |\n|---|---|\n| eq9 .. fig2 | mixed |\n| sim-setup .. sim-end | named |\n");
  CHECK(ids == std::vector<std::string>{"eq9", "fig2", "sim-end", "sim-setup"});
}
