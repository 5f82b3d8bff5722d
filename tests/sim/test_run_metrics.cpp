#include <catch2/catch.hpp>

#include <cmath>

#include "andi/sim/run_metrics.hpp"

using namespace andi;

// [utest->dsn~sim-claims-table~1]
TEST_CASE("run metrics: a time window is half-open, sim1's high-alpha window runs from 5 s to before 15 s",
          "[sim][metrics]") {
  const sim::TimeWindow w = sim::sim1_high_alpha_window(sim::Sim1Timing{});
  CHECK_FALSE(w.contains(4.99));
  CHECK(w.contains(5.0));
  CHECK(w.contains(14.99));
  CHECK_FALSE(w.contains(15.0));
  // The error statistics: from 1 s to the end of any run.
  CHECK_FALSE(sim::error_statistics_window.contains(0.99));
  CHECK(sim::error_statistics_window.contains(1.0));
  CHECK(sim::error_statistics_window.contains(1e9));
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE("run metrics: the running max has no value before a sample and no floor at zero", "[sim][metrics]") {
  sim::RunningMax m;
  CHECK_FALSE(m.value().has_value());
  for (const double v : {-3.0, -7.0, -2.5, -4.0}) m.add(v);
  REQUIRE(m.value().has_value());
  CHECK(*m.value() == -2.5);  // a maximum of negative samples stays negative (the summary floors its own)
  m.add(1.0);
  m.add(0.5);
  CHECK(*m.value() == 1.0);
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE("run metrics: the running mean is the sum over the count", "[sim][metrics]") {
  sim::RunningMean m;
  CHECK_FALSE(m.value().has_value());
  for (const double v : {1.0, 2.0, 6.0}) m.add(v);
  CHECK(*m.value() == 3.0);  // exact: small integers
}

TEST_CASE("run metrics: the RMS of a constant is its magnitude, of (3, -4) sqrt(12.5)", "[sim][metrics]") {
  sim::RootMeanSquare rms;
  CHECK_FALSE(rms.value().has_value());
  rms.add(3.0);
  rms.add(-4.0);
  CHECK(*rms.value() == std::sqrt(12.5));  // the same operations: (9 + 16) / 2, then the root
  sim::RootMeanSquare constant;
  for (int i = 0; i < 10; ++i) constant.add(-0.5);
  CHECK(*constant.value() == 0.5);  // 0.25 and its multiples up to 2.5 are exact
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE("run metrics: the RMS ratio of a signal against itself is 0, against zero 1", "[sim][metrics]") {
  const double reference[] = {0.3, -1.2, 2.5, 0.0, -0.7};
  sim::RmsRatio itself, nothing, ten_percent;
  for (const double r : reference) {
    itself.add(r, r);
    nothing.add(0.0, r);
    ten_percent.add(1.1 * r, r);
  }
  CHECK(*itself.value() == 0.0);
  CHECK(*nothing.value() == 1.0);  // sqrt(sum r^2 / sum r^2)
  // Each miss 1.1 r - r carries the rounding of 1.1 r, about 1.1e-16 |r|, which is 1.1e-15 of the
  // miss 0.1 |r|; the sums and the root add a few 1e-16.
  CHECK(*ten_percent.value() == Approx(0.1).margin(1e-14));
  // No value while the reference is zero in every sample.
  sim::RmsRatio zero_reference;
  zero_reference.add(1.0, 0.0);
  CHECK_FALSE(zero_reference.value().has_value());
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE("run metrics: the settle time restarts when the signal leaves the band", "[sim][metrics]") {
  sim::SettleTime settle(1.0);
  CHECK_FALSE(settle.value_s().has_value());
  settle.add(5.0, 3.0);
  CHECK_FALSE(settle.value_s().has_value());
  settle.add(6.0, -1.0);  // on the band's edge: inside
  settle.add(7.0, 0.5);
  CHECK(settle.value_s() == 6.0);
  settle.add(8.0, -1.5);  // leaves the band below
  CHECK_FALSE(settle.value_s().has_value());
  settle.add(9.0, 0.2);
  settle.add(10.0, 0.9);
  CHECK(settle.value_s() == 9.0);
  settle.add(11.0, 1.0 + 1e-12);  // just outside at the last sample: never settled
  CHECK_FALSE(settle.value_s().has_value());
}
