#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "andi/core/error.hpp"
#include "andi/sim/log_schema.hpp"

namespace {

struct LogSchemaTestRecord {
  double t_s = 0.0;
  double phi_rad = 0.0;
};

}  // namespace

TEST_CASE("run log schema: names in declaration order, each value from its own entry", "[sim][log]") {
  using R = LogSchemaTestRecord;
  andi::sim::LogSchema<R> schema;
  schema.add("t_s", [](const R& r) { return r.t_s; });
  schema.add("phi_rad", [](const R& r) { return r.phi_rad; });
  schema.add("phi_deg", [](const R& r) { return 2.0 * r.phi_rad; });
  CHECK(schema.names() == std::vector<std::string>{"t_s", "phi_rad", "phi_deg"});
  CHECK(schema.size() == 3);
  std::vector<double> row(3, -1.0);
  schema.fill(R{0.5, 0.25}, row);
  CHECK(row == std::vector<double>{0.5, 0.25, 0.5});
  // The same buffer, the next record: every entry rewritten.
  schema.fill(R{0.51, -1.0}, row);
  CHECK(row == std::vector<double>{0.51, -1.0, -2.0});
}

TEST_CASE("run log schema: a duplicated column name and a row of another length are refused", "[sim][log]") {
  using R = LogSchemaTestRecord;
  andi::sim::LogSchema<R> schema;
  schema.add("t_s", [](const R& r) { return r.t_s; });
  schema.add("phi_rad", [](const R& r) { return r.phi_rad; });
  CHECK_THROWS_WITH(schema.add("phi_rad", [](const R& r) { return r.t_s; }),
                    Catch::Contains("'phi_rad' is declared twice"));
  CHECK(schema.size() == 2);
  std::vector<double> short_row(1), long_row(3);
  CHECK_THROWS_AS(schema.fill(R{}, short_row), andi::Error);
  CHECK_THROWS_AS(schema.fill(R{}, long_row), andi::Error);
}
