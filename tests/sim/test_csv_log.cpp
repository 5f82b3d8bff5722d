#include <catch2/catch.hpp>

#include <cstdlib>
#include <limits>

#include "andi/core/error.hpp"
#include "andi/sim/csv_log.hpp"

// [utest->req~closed-loop-runner~1]
TEST_CASE("run log: 17 significant digits round-trip, units in the header, non-finite values refused", "[sim][log]") {
  andi::sim::CsvLog log({"t_s", "phi_rad"});
  log.add_row({0.0, 0.1});
  log.add_row({0.01, 1.0 / 3.0});
  const std::string csv = log.to_csv();
  CHECK(csv.substr(0, csv.find('\n')) == "t_s,phi_rad");
  const auto third = csv.rfind(',');
  CHECK(std::strtod(csv.c_str() + third + 1, nullptr) == 1.0 / 3.0);
  CHECK(log.column("phi_rad") == 1);
  CHECK_THROWS_AS(log.column("psi_rad"), andi::Error);
  CHECK_THROWS_WITH(log.add_row({0.02, std::numeric_limits<double>::quiet_NaN()}),
                    Catch::Contains("non-finite signal 'phi_rad' at t_s = 0.02"));
  CHECK_THROWS_AS(log.add_row({0.0}), andi::Error);
}

// [utest->req~robust-nonfinite-signal~1]
TEST_CASE("run log: the first non-finite value is a NonFiniteSignalError with the signal, time and value",
          "[sim][log][robustness]") {
  andi::sim::CsvLog log({"t_s", "phi_rad", "p_rad_s"});
  const double inf = std::numeric_limits<double>::infinity();
  try {
    log.add_row({0.5, inf, std::numeric_limits<double>::quiet_NaN()});
    FAIL("a non-finite row was accepted");
  } catch (const andi::sim::NonFiniteSignalError& e) {
    CHECK(e.signal == "phi_rad");  // the first of the two, in column order
    CHECK(e.t_s == 0.5);
    CHECK(e.value == inf);
    CHECK_THAT(e.what(), Catch::Contains("'phi_rad' at t_s = 0.5: inf"));
  }
  CHECK(log.rows() == 0);  // nothing of the refused row is kept
}

// [utest->dsn~golden-log-decimation~1]
TEST_CASE("run log: check_row refuses what add_row refuses and stores nothing", "[sim][log]") {
  andi::sim::CsvLog log({"t_s", "phi_rad"});
  log.check_row({0.0, 0.1});
  CHECK(log.rows() == 0);
  CHECK_THROWS_AS(log.check_row({0.0}), andi::Error);
  CHECK_THROWS_AS(log.check_row({0.03, std::numeric_limits<double>::infinity()}), andi::sim::NonFiniteSignalError);
  CHECK(log.rows() == 0);
}
