#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "andi/trace/model.hpp"

using andi::trace::ItemId;
using andi::trace::parse_item_id;

namespace {

rc::Gen<char> name_char() {
  return rc::gen::elementOf(std::string("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-"));
}

rc::Gen<std::string> item_name() {
  return rc::gen::apply(
      [](char first, std::string rest) { return std::string(1, first) + rest; },
      rc::gen::elementOf(std::string("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789")),
      rc::gen::container<std::string>(name_char()));
}

}  // namespace

// [utest->req~trace-spec-syntax~1]
TEST_CASE("item IDs parse type, name and revision", "[trace][model]") {
  const auto id = parse_item_id("req~eq13~1");
  REQUIRE(id);
  CHECK(id->type == "req");
  CHECK(id->name == "eq13");
  CHECK(id->revision == 1);
  CHECK(parse_item_id("dsn~eq65-moment-margins~12")->str() == "dsn~eq65-moment-margins~12");

  for (const char* bad : {"req~eq13", "req~eq13~", "req~~1", "~eq13~1", "Req~eq13~1", "req~eq 13~1", "req~eq13~0",
                          "req~eq13~01", "req~eq13~1 ", "req~-eq13~1", "req~eq13~1~2", ""}) {
    INFO(bad);
    CHECK_FALSE(parse_item_id(bad));
  }
}

// [utest->req~trace-spec-syntax~1]
TEST_CASE("item IDs round-trip through str() for any valid name and revision", "[trace][model][property]") {
  rc::prop("parse(str(id)) == id", [] {
    const ItemId id{*rc::gen::element<std::string>("req", "dsn", "impl", "x"), *item_name(),
                    *rc::gen::inRange(1, 1000000)};
    const auto parsed = parse_item_id(id.str());
    RC_ASSERT(parsed.has_value());
    RC_ASSERT(*parsed == id);
  });
  rc::prop("an ID with a space, tab or newline in it is rejected", [] {
    const ItemId id{"req", *item_name(), *rc::gen::inRange(1, 1000)};
    std::string text = id.str();
    const auto at = *rc::gen::inRange<std::size_t>(0, text.size() + 1);
    text.insert(at, 1, *rc::gen::element(' ', '\t', '\n'));
    RC_ASSERT_FALSE(parse_item_id(text).has_value());
  });
}

// The defect names are the words of the report (andi trace's output); a value outside the
// enumerators (an enum class takes any int) is named "unknown", not left to undefined behaviour.
// [utest->req~trace-checks~1]
TEST_CASE("defect kinds: each has its report name, a value outside the enumerators is \"unknown\"", "[trace][model]") {
  using andi::trace::defect_kind_name;
  using andi::trace::DefectKind;
  CHECK(defect_kind_name(DefectKind::malformed_item) == "malformed-item");
  CHECK(defect_kind_name(DefectKind::dangling_tag) == "dangling-tag");
  CHECK(defect_kind_name(DefectKind::index_id_missing) == "index-id-missing");
  CHECK(defect_kind_name(static_cast<DefectKind>(99)) == "unknown");
}
