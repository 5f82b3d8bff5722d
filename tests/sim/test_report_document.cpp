#include <catch2/catch.hpp>

#include <optional>
#include <string>

#include "andi/core/error.hpp"
#include "andi/sim/report_document.hpp"

using namespace andi;

// [utest->req~bounds-report~1]
TEST_CASE("report document: a table renders as the Markdown table of the bounds reports, its facts at their keys",
          "[sim][bounds][report-document]") {
  sim::ReportDocument d;
  d.blocks.emplace_back(sim::ReportHeading{2, "Runs"});
  sim::ReportTable t{{"seed", "sup L"}, {}};
  t.rows.push_back({sim::fact("runs.0.seed", 7), sim::fact("runs.0.sup_L", 0.125)});
  t.rows.push_back({sim::fact("runs.1.seed", 8), sim::shown(1.0 / 3.0)});
  d.blocks.emplace_back(t);
  CHECK(sim::report_markdown(d) == "## Runs\n\n| seed | sup L |\n|---|---|\n| 7 | 0.125 |\n| 8 | 0.333333 |\n");
  // The Markdown-only cell is not in the JSON; the list is indexed by the key's digits.
  CHECK(sim::report_json(d).dump() == R"({"runs":[{"seed":7,"sup_L":0.125},{"seed":8}]})");
}

// [utest->req~bounds-report~1]
TEST_CASE(
    "report document: a fact reads the same in both formats, an absent value is none in Markdown and null in JSON",
    "[sim][bounds][report-document]") {
  sim::ReportText p;
  p << "R = " << sim::fact("radius.R", 2000.0) << ", c* = " << sim::fact("direct.c_star", std::optional<double>())
    << ", " << sim::fact("contained", sim::ReportFlag{false, "contained", "NOT contained"}) << ".";
  sim::ReportDocument d;
  d.blocks.emplace_back(sim::ReportParagraph{p});
  d.blocks.emplace_back(sim::ReportRecord{{sim::fact("case", "first")}});  // JSON only
  d.blocks.emplace_back(sim::ReportParagraph{"End."});
  CHECK(sim::report_markdown(d) == "R = 2000, c* = none, NOT contained.\n\nEnd.\n");
  const nlohmann::json j = sim::report_json(d);
  CHECK(j.dump() == R"({"case":"first","contained":false,"direct":{"c_star":null},"radius":{"R":2000.0}})");
  d.trailing_blank_line = true;
  CHECK(sim::report_markdown(d) == "R = 2000, c* = none, NOT contained.\n\nEnd.\n\n");
}

// [utest->req~bounds-report~1]
TEST_CASE("report document: a verdict reads as the reports print it, and one key cannot take two values",
          "[sim][bounds][report-document]") {
  const stability::Verdict v{stability::Outcome::holds, 0.5, "lambda_min(H) > 0"};
  sim::ReportText cells;
  cells << sim::fact("a", sim::ReportVerdict{v, sim::VerdictText::outcome_detail}) << " / "
        << sim::shown(sim::ReportVerdict{v, sim::VerdictText::outcome_margin_detail}) << " / "
        << sim::shown(sim::ReportVerdict{v, sim::VerdictText::outcome_margin});
  sim::ReportDocument d;
  d.blocks.emplace_back(sim::ReportParagraph{cells});
  CHECK(sim::report_markdown(d) == "holds: lambda_min(H) > 0 / holds (margin 0.5): lambda_min(H) > 0 / holds (0.5)\n");
  CHECK(sim::report_json(d).at("a") == sim::verdict_json(v));
  // The same fact twice is one entry; a second, different value for its key is refused.
  d.blocks.emplace_back(sim::ReportRecord{{sim::fact("b", 1.0), sim::fact("b", 1.0)}});
  CHECK(sim::report_json(d).at("b") == 1.0);
  d.blocks.emplace_back(sim::ReportRecord{{sim::fact("b", 2.0)}});
  CHECK_THROWS_AS(sim::report_json(d), Error);
  // A JSON value has no Markdown.
  sim::ReportDocument raw;
  raw.blocks.emplace_back(sim::ReportParagraph{sim::shown(nlohmann::json::array())});
  CHECK_THROWS_AS(sim::report_markdown(raw), Error);
}

// [utest->req~bounds-report~1]
TEST_CASE("report document: a fact set places each fact once, in the text or in the record",
          "[sim][bounds][report-document]") {
  sim::ReportFactSet s;
  s.add(sim::fact("t.h", 0.25));
  s.add(sim::fact("t.c0", 3.0));
  const sim::ReportFact h = s.take("t.h");
  CHECK(h.key == "t.h");
  CHECK_THROWS_AS(s.take("t.h"), Error);
  CHECK_THROWS_AS(s.take("t.none"), Error);
  sim::ReportDocument d;
  d.blocks.emplace_back(sim::ReportParagraph{h});
  d.blocks.emplace_back(s.rest());
  CHECK(sim::report_markdown(d) == "0.25\n");
  CHECK(sim::report_json(d).dump() == R"({"t":{"c0":3.0,"h":0.25}})");
}
