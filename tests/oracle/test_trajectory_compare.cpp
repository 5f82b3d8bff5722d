#include <catch2/catch.hpp>

#include "andi/oracle/trajectory_compare.hpp"

using namespace andi::oracle;

namespace {
const char* kRef = "t_s,x_m,y_m\n0,0,10\n0.5,1,10\n1,2,10\n";
}  // namespace

// [utest->req~trajectory-compare~1]
TEST_CASE("compare: identical logs are within, a column off by more than atol + rtol range is named with its time",
          "[oracle]") {
  const Table ref = parse_csv(kRef, "ref");
  REQUIRE(ref.rows() == 3);
  CHECK(compare(ref, ref, {}).within());
  const Table other = parse_csv("t_s,y_m,x_m\n0,10,0\n0.5,10,1.3\n1,10,2\n", "other");  // column order may differ
  Tolerances tol;
  tol.fallback = {0.0, 0.1};  // 0.1 of x's range 2: 0.2 allowed
  const Comparison c = compare(ref, other, tol);
  CHECK_FALSE(c.within());
  const ColumnResult* w = c.worst();
  REQUIRE(w);
  CHECK(w->column == "x_m");
  CHECK(w->time == 0.5);
  CHECK(w->worst_error == Approx(0.3));
  CHECK(w->worst_excess == Approx(1.5));
  tol.columns["x_m"] = {0.35, 0.0};
  CHECK(compare(ref, other, tol).within());
  CHECK_THAT(format_comparison(c, "ref", "other"), Catch::Contains("worst: x_m, |error| 0.3 at t = 0.5"));
}

// [utest->req~trajectory-compare~1]
TEST_CASE("compare: stage 1 stops on different columns, rows or grid", "[oracle]") {
  const Table ref = parse_csv(kRef, "ref");
  const Comparison missing = compare(ref, parse_csv("t_s,x_m\n0,0\n0.5,1\n1,2\n", "o"), {});
  CHECK_FALSE(missing.grid_ok);
  CHECK(missing.problems == std::vector<std::string>{"column 'y_m' is missing"});
  const Comparison rows = compare(ref, parse_csv("t_s,x_m,y_m\n0,0,10\n", "o"), {});
  CHECK(rows.problems == std::vector<std::string>{"1 rows against the reference's 3"});
  const Comparison grid = compare(ref, parse_csv("t_s,x_m,y_m\n0,0,10\n0.6,1,10\n1,2,10\n", "o"), {});
  CHECK_THAT(grid.problems.at(0), Catch::Contains("the grid departs at row 2"));
}

// [utest->req~trajectory-compare~1]
TEST_CASE("compare: unusable CSV and tolerance files are refused naming line and column", "[oracle]") {
  CHECK_THROWS_WITH(parse_csv("", "a.csv"), Catch::Contains("a.csv: no header line"));
  CHECK_THROWS_WITH(parse_csv("t,x\n0,1\n1\n", "a.csv"), Catch::Contains("a.csv:3: 1 values for 2 columns"));
  CHECK_THROWS_WITH(parse_csv("t,x\n0,abc\n", "a.csv"),
                    Catch::Contains("a.csv:2: column 'x': 'abc' is not a finite number"));
  CHECK_THROWS_WITH(parse_csv("t,x\n0,nan\n", "a.csv"), Catch::Contains("not a finite number"));
  CHECK_THROWS_WITH(parse_csv("t,t\n0,1\n", "a.csv"), Catch::Contains("appears twice"));
  // Finding F6 (the csv fuzz target): a header line of only CR LF, or an empty first line, gave a
  // table without columns.
  CHECK_THROWS_AS(parse_csv("\r\n", "a.csv"), CsvFormatError);
  CHECK_THROWS_WITH(parse_csv("\r\n", "a.csv"), "a.csv:1: column 1: the header line is empty (no column names)");
  CHECK_THROWS_WITH(parse_csv("\n0,1\n", "a.csv"), "a.csv:1: column 1: the header line is empty (no column names)");
  CHECK_THROWS_WITH(parse_csv("\r", "a.csv"), "a.csv:1: column 1: the header line is empty (no column names)");
  CHECK_THROWS_WITH(parse_tolerances("{", "tol.json"), Catch::Contains("malformed JSON"));
  CHECK_THROWS_WITH(parse_tolerances(R"({"default": {"atol": -1}})", "tol.json"),
                    Catch::Contains("'atol' must be a number >= 0"));
  CHECK_THROWS_WITH(parse_tolerances(R"({"defaults": {}})", "tol.json"), Catch::Contains("unknown key 'defaults'"));
  const Tolerances t = parse_tolerances(R"({"default": {"rtol": 1e-7}, "columns": {"x": {"atol": 0.5}}})", "tol.json");
  CHECK(t.of("y").rtol == 1e-7);
  CHECK(t.of("x").atol == 0.5);
}

// Finding F2 of the robustness report: a number past a double's range in a tolerances file escaped
// as nlohmann's exception; every JSON reader of the oracle now gives an andi::Error with the file,
// line and column, and refuses a value of the wrong shape before reading it.
// [utest->dsn~json-errors-name-the-place~1]
TEST_CASE("tolerances and column maps: bad JSON is an andi::Error naming the file, line and column",
          "[oracle][robustness]") {
  CHECK_THROWS_AS(parse_tolerances(R"({"default": {"atol": 1e400}})", "tol.json"), andi::Error);
  CHECK_THROWS_WITH(parse_tolerances(R"({"default": {"atol": 1e400}})", "tol.json"),
                    "tolerances tol.json: malformed JSON at line 1, column 22: number overflow parsing '1e400' (not a "
                    "finite double)");
  CHECK_THROWS_WITH(parse_tolerances("{\n \"default\": {\"rtol\": }}", "tol.json"),
                    Catch::StartsWith("tolerances tol.json: malformed JSON at line 2, column 22: "));
  CHECK_THROWS_WITH(parse_tolerances(R"({"default": 5})", "tol.json"),
                    "tolerances tol.json default: expected an object {\"atol\": a, \"rtol\": r}, got 5");
  CHECK_THROWS_WITH(parse_tolerances(R"({"columns": [1]})", "tol.json"),
                    "tolerances tol.json: 'columns' must be an object {name: {...}}, got [1]");
  CHECK_THROWS_WITH(parse_tolerances(R"({"columns": {"x": true}})", "tol.json"),
                    Catch::Contains("tolerances tol.json column x: expected an object"));
  CHECK_THROWS_AS(parse_column_map(R"({"a": "b",})", "map.json"), andi::Error);
  CHECK_THROWS_WITH(parse_column_map(R"({"a": 1e999})", "map.json"),
                    Catch::StartsWith("column map map.json: malformed JSON at line 1, column 7: number overflow"));
}

// Finding F1 of the robustness report: compare() of tables without rows read the first grid value
// of an empty column; it now refuses them, naming the table.
// [utest->dsn~cli-log-needs-rows~1]
TEST_CASE("compare: a table without data rows is refused naming its source", "[oracle][robustness]") {
  const Table header_only = parse_csv("t_s,x_m\n", "header-only.csv");
  REQUIRE(header_only.rows() == 0);
  CHECK_THROWS_AS(compare(header_only, header_only, {}), EmptyTableError);
  CHECK_THROWS_WITH(compare(header_only, header_only, {}), "header-only.csv: no data rows after the header");
  const Table ref = parse_csv(kRef, "ref");
  CHECK_THROWS_WITH(compare(ref, header_only, {}), "header-only.csv: no data rows after the header");
  CHECK_THROWS_WITH(compare(header_only, ref, {}), "header-only.csv: no data rows after the header");
  CHECK_THROWS_WITH(compare(Table{}, ref, {}), "a table: no data rows after the header");
}

// [utest->req~compare-column-map~1]
TEST_CASE("compare: another tool's column names are mapped onto ours", "[oracle][compare]") {
  const Table ref = parse_csv(kRef, "ref");
  Table other = parse_csv("t_s,X,Y\n0,0,10\n0.5,1,10\n1,2,10\n", "other");
  CHECK_FALSE(compare(ref, other, {}).grid_ok);
  rename_columns(other, parse_column_map(R"({"X": "x_m", "Y": "y_m"})", "map.json"), "map.json");
  CHECK(compare(ref, other, {}).within());
  Table again = parse_csv("t_s,X,Y\n0,0,10\n", "other");
  CHECK_THROWS_WITH(rename_columns(again, {{"Z", "x_m"}}, "map.json"),
                    Catch::Contains("map.json: column 'Z' is not in the log"));
  CHECK_THROWS_WITH(rename_columns(again, {{"X", "Y"}}, "map.json"),
                    Catch::Contains("two columns are named 'Y' after mapping"));
  CHECK_THROWS_WITH(parse_column_map(R"({"X": 3})", "map.json"), Catch::Contains("'X' must map to a column name"));
  CHECK_THROWS_WITH(parse_column_map("[1]", "map.json"), Catch::Contains("expected a JSON object"));
}

// [utest->req~compare-stages~1]
TEST_CASE("compare: the report reads in the frame's order and names the first stage that departs",
          "[oracle][compare]") {
  // The NN output departs at t = 0.5, the plant (phi) follows at t = 1; the command never.
  const Table ref = parse_csv("t_s,phi_rad,nu_ad_rad_s2,phi_cmd_rad\n0,0,0,1\n0.5,0,0,1\n1,0,0,1\n", "ref");
  const Table other = parse_csv("t_s,phi_rad,nu_ad_rad_s2,phi_cmd_rad\n0,0,0,1\n0.5,0,0.1,1\n1,5,0.2,1\n", "other");
  const Comparison c = compare(ref, other, {});
  REQUIRE(c.first_departure());
  CHECK(c.first_departure()->column == "nu_ad_rad_s2");
  CHECK(c.first_departure()->stage == FrameStage::network);
  CHECK(*c.first_departure()->first_outside_time == 0.5);
  CHECK(c.worst()->column == "phi_rad");  // the largest error is not where it began
  const std::string report = format_comparison(c, "ref", "other");
  CHECK_THAT(report, Catch::Contains("first departure: stage NN, column nu_ad_rad_s2 at t = 0.5"));
  // Stages in the order of the frame: command, NN, plant, whatever the columns' order.
  const auto command = report.find("[command]"), nn = report.find("[NN]"), plant = report.find("[plant]");
  REQUIRE(command != std::string::npos);
  CHECK(command < nn);
  CHECK(nn < plant);
  // At the same time the earlier stage is named.
  const Table both = parse_csv("t_s,phi_rad,nu_ad_rad_s2,phi_cmd_rad\n0,0,0,1\n0.5,1,0.1,1\n1,5,0.2,1\n", "both");
  CHECK(compare(ref, both, {}).first_departure()->column == "nu_ad_rad_s2");
  CHECK(compare(ref, ref, {}).first_departure() == nullptr);
}
