#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "andi/aircraft/f15_aero_coefficients.hpp"
#include "printed_values.hpp"

using namespace andi::aircraft::f15;
using andi::testing::printed_tolerance;

namespace {

// The model source evaluated its check values (source section 5) with K = 57.2957795131 degrees per
// radian; the arguments here are formed the same way, so that the comparison tests the
// coefficient functions alone.
constexpr double K = 57.2957795131;
double R(double alpha_deg) { return alpha_deg / K; }
double D(double ds_deg) { return ds_deg / K; }
double B(double beta_deg) { return std::abs(beta_deg) / K; }
double Bs(double beta_deg) { return beta_deg / K; }
double U(double dr_deg) { return std::abs(dr_deg) / K; }

}  // namespace

// [utest->req~aero-model~1]
// [utest->dsn~aero-corrections~1]
// [utest->dsn~aero-breakpoints~1]
TEST_CASE("F-15 model: every coefficient function against the 120 check values of source section 5.1",
          "[aircraft][aero][check-values]") {
  struct Check {
    int id;
    const char* what;
    double computed;
    const char* printed;  // the column "this model", as printed
  };
  const std::vector<Check> checks{
      {1, "CFZB(alpha=-10, ds=0)", cfzb(R(-10), D(0)), "-0.61400374"},
      {2, "CFZB(alpha=0, ds=0)", cfzb(R(0), D(0)), "-0.00369376"},
      {3, "CFZB(alpha=5, ds=-10)", cfzb(R(5), D(-10)), "0.26016218"},
      {4, "CFZB(alpha=10, ds=0)", cfzb(R(10), D(0)), "0.65239336"},
      {5, "CFZB(alpha=20, ds=5)", cfzb(R(20), D(5)), "1.252756"},
      {6, "CFZB(alpha=30, ds=-20)", cfzb(R(30), D(-20)), "1.4637344"},
      {7, "CFZB(alpha=45, ds=0)", cfzb(R(45), D(0)), "1.7096353"},
      {8, "CFZB(alpha=60, ds=-10)", cfzb(R(60), D(-10)), "1.2421213"},
      {9, "CFXB(alpha=-5, ds=0)", cfxb(R(-5), D(0)), "0.038861005"},
      {10, "CFXB(alpha=0, ds=0)", cfxb(R(0), D(0)), "0.018069284"},
      {11, "CFXB(alpha=10, ds=-5)", cfxb(R(10), D(-5)), "0.086890591"},
      {12, "CFXB(alpha=21, ds=0)", cfxb(R(21), D(0)), "0.61009172"},
      {13, "CFXB(alpha=25, ds=-10)", cfxb(R(25), D(-10)), "0.75191541"},
      {14, "CFXB(alpha=30, ds=0)", cfxb(R(30), D(0)), "0.93115306"},
      {15, "CFXB(alpha=40, ds=0)", cfxb(R(40), D(0)), "1.2962369"},
      {16, "CFXB(alpha=60, ds=5)", cfxb(R(60), D(5)), "1.8155371"},
      {17, "CMM1(alpha=-10, ds=0)", cmm1(R(-10), D(0)), "-0.001055149"},
      {18, "CMM1(alpha=0, ds=-10)", cmm1(R(0), D(-10)), "0.081270013"},
      {19, "CMM1(alpha=5, ds=0)", cmm1(R(5), D(0)), "-0.0099808271"},
      {20, "CMM1(alpha=10, ds=-15)", cmm1(R(10), D(-15)), "0.068415107"},
      {21, "CMM1(alpha=20, ds=-20)", cmm1(R(20), D(-20)), "0.0143285"},
      {22, "CMM1(alpha=35, ds=-25)", cmm1(R(35), D(-25)), "-0.10073057"},
      {23, "CMM1(alpha=50, ds=0)", cmm1(R(50), D(0)), "-0.41465562"},
      {24, "CMM1(alpha=60, ds=10)", cmm1(R(60), D(10)), "-0.56725543"},
      {25, "CMLB(alpha=0, beta=9)", cml1(R(0), B(9)) * epa02s(9), "-0.014060592"},
      {26, "CMLB(alpha=10, beta=-10)", cml1(R(10), B(-10)) * epa02s(-10), "0.021786173"},
      {27, "CMLB(alpha=20, beta=2)", cml1(R(20), B(2)) * epa02s(2), "-0.0088955294"},
      {28, "CMLB(alpha=30, beta=14)", cml1(R(30), B(14)) * epa02s(14), "-0.027536776"},
      {29, "CMLB(alpha=45, beta=-5)", cml1(R(45), B(-5)) * epa02s(-5), "0.0086897694"},
      {30, "CMLB(alpha=60, beta=19)", cml1(R(60), B(19)) * epa02s(19), "-0.044367814"},
      {31, "CMNB(alpha=0, beta=4, ds=0)", cmn1(R(0), B(4), D(0)) * epa02s(4), "0.019046028"},
      {32, "CMNB(alpha=10, beta=-10, ds=-10)", cmn1(R(10), B(-10), D(-10)) * epa02s(-10), "-0.013401948"},
      {33, "CMNB(alpha=25, beta=3, ds=0)", cmn1(R(25), B(3), D(0)) * epa02s(3), "-0.0067632913"},
      {34, "CMNB(alpha=40, beta=9, ds=-20)", cmn1(R(40), B(9), D(-20)) * epa02s(9), "-0.027123564"},
      {35, "CMNB(alpha=60, beta=-15, ds=5)", cmn1(R(60), B(-15), D(5)) * epa02s(-15), "0.020944917"},
      {36, "CFYB(alpha=0, beta=9, ds=0)", cfy1(R(0), B(9), D(0)) * epa02l(9), "-0.16295045"},
      {37, "CFYB(alpha=15, beta=-5, ds=-10)", cfy1(R(15), B(-5), D(-10)) * epa02l(-5), "0.088882133"},
      {38, "CFYB(alpha=30, beta=14, ds=0)", cfy1(R(30), B(14), D(0)) * epa02l(14), "-0.15284783"},
      {39, "CFYB(alpha=45, beta=4, ds=0)", cfy1(R(45), B(4), D(0)) * epa02l(4), "-0.035775409"},
      {40, "CFYB(alpha=60, beta=-20, ds=10)", cfy1(R(60), B(-20), D(10)) * epa02l(-20), "0.31643616"},
      {41, "CMMQ(alpha=-10)", cmmq(R(-10)), "-7.3039048"},
      {42, "CMMQ(alpha=0)", cmmq(R(0)), "-3.8386262"},
      {43, "CMMQ(alpha=5)", cmmq(R(5)), "-5.4481782"},
      {44, "CMMQ(alpha=10)", cmmq(R(10)), "-3.9990932"},
      {45, "CMMQ(alpha=13)", cmmq(R(13)), "19.764449"},
      {46, "CMMQ(alpha=15)", cmmq(R(15)), "-23.615163"},
      {47, "CMMQ(alpha=20)", cmmq(R(20)), "-7.2675708"},
      {48, "CMMQ(alpha=30)", cmmq(R(30)), "-6.4697044"},
      {49, "CMMQ(alpha=40)", cmmq(R(40)), "-7.9841851"},
      {50, "CMMQ(alpha=50)", cmmq(R(50)), "-5.7356388"},
      {51, "CMMQ(alpha=60)", cmmq(R(60)), "-3.8432094"},
      {52, "CMLP(alpha=-10)", cmlp(R(-10)), "-0.16536625"},
      {53, "CMLP(alpha=0)", cmlp(R(0)), "-0.24963201"},
      {54, "CMLP(alpha=10)", cmlp(R(10)), "-0.20285091"},
      {55, "CMLP(alpha=18)", cmlp(R(18)), "-0.19143973"},
      {56, "CMLP(alpha=19)", cmlp(R(19)), "-0.17085135"},
      {57, "CMLP(alpha=22)", cmlp(R(22)), "-0.11340651"},
      {58, "CMLP(alpha=30)", cmlp(R(30)), "-0.080929876"},
      {59, "CMLP(alpha=45)", cmlp(R(45)), "-0.20117068"},
      {60, "CMLP(alpha=60)", cmlp(R(60)), "-0.32802377"},
      {61, "CMNR(alpha=-10)", cmnr(R(-10)), "-0.2805"},
      {62, "CMNR(alpha=-2)", cmnr(R(-2)), "-0.25860045"},
      {63, "CMNR(alpha=10)", cmnr(R(10)), "-0.28037967"},
      {64, "CMNR(alpha=30)", cmnr(R(30)), "-0.096734481"},
      {65, "CMNR(alpha=45)", cmnr(R(45)), "-0.10969532"},
      {66, "CMNR(alpha=50)", cmnr(R(50)), "-0.098308231"},
      {67, "CMNR(alpha=60)", cmnr(R(60)), "-0.11"},
      {68, "CLDAD(alpha=0, ds=0)", cldad(R(0), D(0)), "0.00057626"},
      {69, "CLDAD(alpha=10, ds=-10)", cldad(R(10), D(-10)), "0.00051431485"},
      {70, "CLDAD(alpha=30, ds=0)", cldad(R(30), D(0)), "0.00024042746"},
      {71, "CLDAD(alpha=50, ds=0)", cldad(R(50), D(0)), "0.00022994177"},
      {72, "CNDRD(alpha=0, beta=0)", cndrd(R(0), Bs(0), U(0), D(0)), "-0.00153402"},
      {73, "CNDRD(alpha=10, beta=9)", cndrd(R(10), Bs(9), U(0), D(0)), "-0.0012493117"},
      {74, "CNDRD(alpha=30, beta=-10)", cndrd(R(30), Bs(-10), U(0), D(0)), "-0.00028419939"},
      {75, "CNDRD(alpha=50, beta=0)", cndrd(R(50), Bs(0), U(0), D(0)), "-0.00015713132"},
      {76, "CYDTD(alpha=0, ds=0)", cydtd(R(0), D(0)), "-0.00157745"},
      {77, "CYDTD(alpha=10, ds=-10)", cydtd(R(10), D(-10)), "-0.0015910483"},
      {78, "CYDTD(alpha=30, ds=0)", cydtd(R(30), D(0)), "0.00052925985"},
      {79, "CYDTD(alpha=45, ds=-15)", cydtd(R(45), D(-15)), "0.0025185325"},
      {80, "CYDTD(alpha=60, ds=0)", cydtd(R(60), D(0)), "0.0045535959"},
      {81, "CLDTD(alpha=0, ds=0)", cldtd(R(0), D(0)), "0.00066663"},
      {82, "CLDTD(alpha=20, ds=-10)", cldtd(R(20), D(-10)), "0.00077267958"},
      {83, "CLDTD(alpha=40, ds=5)", cldtd(R(40), D(5)), "0.00010972506"},
      {84, "CLDTD(alpha=60, ds=0)", cldtd(R(60), D(0)), "0.00024671027"},
      {85, "CNDTD(alpha=0, ds=0)", cndtd(R(0), D(0)), "0.00058286"},
      {86, "CNDTD(alpha=30, ds=-20)", cndtd(R(30), D(-20)), "-0.00010082795"},
      {87, "CNDTD(alpha=60, ds=10)", cndtd(R(60), D(10)), "-0.00082951281"},
      {88, "CFYR(alpha=0)", cfyr(R(0)), "0.35468605"},
      {89, "CFYR(alpha=15)", cfyr(R(15)), "0.1023025"},
      {90, "CFYR(alpha=25)", cfyr(R(25)), "-0.22177319"},
      {91, "CFYR(alpha=30)", cfyr(R(30)), "0.0018977967"},
      {92, "CFYP(alpha=0)", cfyp(R(0)), "0.014606188"},
      {93, "CFYP(alpha=20)", cfyp(R(20)), "0.013884929"},
      {94, "CFYP(alpha=30)", cfyp(R(30)), "0.0023542326"},
      {95, "CYDAD(alpha=10)", cydad(R(10)), "-1.670484e-05"},
      {96, "CYDAD(alpha=35)", cydad(R(35)), "0.00039125311"},
      {97, "CYDAD(alpha=40)", cydad(R(40)), "0.00068480062"},
      {98, "CYDAD(alpha=50)", cydad(R(50)), "0.00089947393"},
      {99, "CYDRD(alpha=0, dr=19)", cydrd(R(0), U(19)), "0.0026104052"},
      {100, "CYDRD(alpha=20, dr=-20)", cydrd(R(20), U(-20)), "0.0021882227"},
      {101, "CYDRD(alpha=40, dr=9)", cydrd(R(40), U(9)), "0.00049005832"},
      {102, "CLDRD(alpha=0, dr=19)", cldrd(R(0), U(19)), "0.00012902699"},
      {103, "CLDRD(alpha=20, dr=-20)", cldrd(R(20), U(-20)), "2.503499e-05"},
      {104, "CLDRD(alpha=40, dr=9)", cldrd(R(40), U(9)), "7.567754e-05"},
      {105, "CMLR(alpha=0)", cmlr(R(0)), "0.03515391"},
      {106, "CMLR(alpha=30)", cmlr(R(30)), "0.0012723544"},
      {107, "CMLR(alpha=50)", cmlr(R(50)), "0.069941499"},
      {108, "CMNP(alpha=0)", cmnp(R(0)), "-0.00635409"},
      {109, "CMNP(alpha=30)", cmnp(R(30)), "-0.093207341"},
      {110, "CMNP(alpha=45)", cmnp(R(45)), "0.0018404982"},
      {111, "CNDAD(alpha=0)", cndad(R(0), 0.0), "8.228887e-05"},
      {112, "CNDAD(alpha=40)", cndad(R(40), 0.0), "-9.851180e-05"},
      {113, "CYRB(alpha=55, beta=4)", cyrb(R(55), Bs(4)), "0.15303238"},
      {114, "CYRB(alpha=55, beta=-5)", cyrb(R(55), Bs(-5)), "-6.777454e-14"},
      {115, "CYRB(alpha=50, beta=-10)", cyrb(R(50), Bs(-10)), "0"},
      {116, "CNRB(alpha=60, beta=4)", cnrb(R(60), Bs(4)), "0.033698458"},
      {117, "CNRB(alpha=60, beta=14)", cnrb(R(60), Bs(14)), "0.013925759"},
      {118, "CNRB(alpha=60, beta=-5)", cnrb(R(60), Bs(-5)), "0.010493653"},
      {119, "DCLB(alpha=-5)", dclb(R(-5)), "-6.000000e-05"},
      {120, "DCLB(alpha=5)", dclb(R(5)), "-3.743056e-05"},
  };
  REQUIRE(checks.size() == 120);
  int passed = 0;
  for (const Check& c : checks) {
    const double expected = std::strtod(c.printed, nullptr);
    const double tol = printed_tolerance(c.printed, 8);
    INFO("#" << c.id << " " << c.what << ": computed " << c.computed << ", printed " << c.printed << ", tolerance "
             << tol);
    CHECK(std::abs(c.computed - expected) <= tol);
    if (std::abs(c.computed - expected) <= tol) ++passed;
  }
  CHECK(passed == 120);
}

// [utest->req~aero-model~1]
TEST_CASE("F-15 model: EPA02S and EPA02L are odd C1 steps from -1 to +1, zero at beta = 0",
          "[aircraft][aero][property]") {
  CHECK(epa02s(0.0) == 0.0);
  CHECK(epa02l(0.0) == 0.0);
  for (const double b : {1.0, 1.5, 7.0, 90.0}) {
    CHECK(epa02s(b) == 1.0);
    CHECK(epa02s(-b) == -1.0);
  }
  for (const double b : {5.0, 6.0, 20.0}) {
    CHECK(epa02l(b) == 1.0);
    CHECK(epa02l(-b) == -1.0);
  }
  // Zero slope where the steps meet the constants (one-sided differences, h = 1e-6 deg: the
  // slope of a C1 smoothstep there is O(h)).
  constexpr double h = 1e-6;
  for (const double b : {-1.0, 1.0}) {
    CHECK(std::abs((epa02s(b + h) - epa02s(b - h)) / (2.0 * h)) <= 1e-5);
  }
  for (const double b : {-5.0, 5.0}) {
    CHECK(std::abs((epa02l(b + h) - epa02l(b - h)) / (2.0 * h)) <= 1e-5);
  }
  rc::prop("odd and monotone", [] {
    const double b = *rc::gen::inRange(-3000, 3000) / 100.0;
    const double step = *rc::gen::inRange(1, 100) / 100.0;
    // Odd to rounding: both sides are a few operations on numbers of size <= 10.
    RC_ASSERT(std::abs(epa02s(-b) + epa02s(b)) <= 8.0 * std::numeric_limits<double>::epsilon());
    RC_ASSERT(std::abs(epa02l(-b) + epa02l(b)) <= 8.0 * std::numeric_limits<double>::epsilon());
    RC_ASSERT(epa02s(b + step) >= epa02s(b));
    RC_ASSERT(epa02l(b + step) >= epa02l(b));
    RC_ASSERT(std::abs(epa02s(b)) <= 1.0);
    RC_ASSERT(std::abs(epa02l(b)) <= 1.0);
  });
}

namespace {

// The left limit, the right limit and the jump of f at a branch constant c (the value at c
// itself belongs to one of the two branches).
struct Limits {
  double left;
  double right;
  double jump() const { return right - left; }
};
template <typename F>
Limits limits_at(F f, double c) {
  return {f(std::nextafter(c, -1e9)), f(std::nextafter(c, 1e9))};
}

}  // namespace

// The source is single-precision Fortran: its branch constants and hand-over cubics are
// printed as float32 numbers (-0.6000000238 = float32(-0.6), 0.7853999734 = float32(0.7854),
// -2705.3000488281, 35.9903717041, ...). A hand-over cubic built to meet a fit at a
// breakpoint therefore meets it only to the accuracy of a float32 evaluation of both: the
// textbook bound for a degree-n polynomial by Horner's rule, 2 n u sum_k |c_k x^k| with
// u = 2^-24, summed over the two sides. The tolerances below are that bound, with the term
// sums sum_k |c_k x^k| of the model source's coefficient blocks at the breakpoint (a constant
// branch contributes nothing). A single wrong digit in a coefficient of the order of the
// printed ones, as the [C#] corrections repair, gives jumps far above them (C3: 5.0 in CMMQ,
// C5: 1.2e-2 in CFYR, C6: 54 in CFYR).
// [utest->req~aero-model~1]
// [utest->dsn~aero-breakpoints~1]
// [utest->dsn~aero-corrections~1]
TEST_CASE("F-15 model: continuity at every branch constant, to the source's single precision",
          "[aircraft][aero][continuity]") {
  struct Breakpoint {
    const char* what;
    double (*f)(double);
    double c;
    double tolerance;
  };
  const std::vector<Breakpoint> breakpoints{
      {"CMMQ at 14.5 deg", cmmq, 0.25307, 1.88e-3},   // sums 1750 (n = 9), 8.49 (n = 3)
      {"CMMQ at 17 deg", cmmq, 0.29671, 7.66e-4},     // 480 (3), 831 (6)
      {"CFYP at 30 deg", cfyp, 0.52359998, 3.61e-4},  // 337 (9), 0.00237 (3)
      {"CFYP at 35 deg", cfyp, 0.610865, 7.00e-8},    // 0.196 (3), constant 0
      {"CFYR at -4 deg", cfyr, -0.06981, 1.25e-7},    // constant 0.35, 0.35 (3)
      {"CFYR at 0 deg", cfyr, 0.0, 5.43e-7},          // 0.69 (3), 0.355 (7)
      {"CFYR at 30 deg", cfyr, 0.523599, 1.36e-3},    // 1620 (7), 0.00194 (3)
      {"CFYR at 35 deg", cfyr, 0.61087, 2.27e-7},     // 0.634 (3), constant 0
      {"CYDAD at 32 deg", cydad, 0.55851, 1.65e-8},   // 0.0172 (8), 0.000239 (3)
      {"CYDAD at 35 deg", cydad, 0.61087, 7.70e-6},   // 0.000426 (3), 7.17 (9)
      {"CMLP at 17 deg", cmlp, 0.29671, 3.19e-6},     // 3.28 (8), 0.164 (3)
      {"CMLP at 20 deg", cmlp, 0.34907, 3.94e-6},     // 0.952 (3), 6.03 (5)
      {"CMLR at 45 deg", cmlr, 0.7854, 1.75e-4},      // 184 (8), 0.0926 (3)
      {"CMLR at 50 deg", cmlr, 0.87266, 6.16e-3},     // 0.175 (3), 5740 (9)
      {"DCLB at 0 deg", dclb, 0.0, 0.0},              // constant, and 0 at R = 0
      {"DCLB at 12 deg", dclb, 0.209434, 1.29e-10},   // 0.00036 (3), constant 0
      {"CMNP at 32 deg", cmnp, 0.55851, 2.91e-4},     // 271 (9), 0.0702 (3)
      {"CMNP at 35 deg", cmnp, 0.61087, 1.74e-3},     // 0.179 (3), 1620 (9)
      {"CMNR at -4 deg", cmnr, -0.069813, 1.00e-7},   // constant, 0.28 (3)
      {"CMNR at 0 deg", cmnr, 0.0, 4.60e-7},          // 0.632 (3), 0.281 (7)
      {"CMNR at 45 deg", cmnr, 0.78539801, 2.42e-3},  // 2900 (7), 0.11 (3)
      {"CMNR at 55 deg", cmnr, 0.95993102, 1.72e-7},  // 0.48 (3), constant
  };
  for (const Breakpoint& b : breakpoints) {
    const Limits l = limits_at(b.f, b.c);
    INFO(b.what << ": left " << l.left << ", right " << l.right << ", jump " << l.jump());
    CHECK(std::abs(l.jump()) <= b.tolerance);
  }

  // The blend of CFXB is exactly continuous (F2 = 0 at A1 and 1 at A2), at any delta_s.
  for (const double ds : {-20.0, 0.0, 10.0}) {
    for (const double c : {0.34906585, 0.52359878}) {
      const Limits l = limits_at([ds](double r) { return cfxb(r, D(ds)); }, c);
      CHECK(std::abs(l.jump()) <= 1e-14);
    }
  }
}

// [utest->req~aero-model~1]
// [utest->dsn~aero-breakpoints~1]
TEST_CASE("F-15 model: the jumps and limits the model source states are as stated", "[aircraft][aero][continuity]") {
  // 3.8: CFYR continuous at 30 deg to "0.00190 vs 0.00194", and 2e-8 against 0 at 35 deg.
  const Limits cfyr30 = limits_at(cfyr, 0.523599);
  CHECK(std::abs(cfyr30.left - 0.00190) <= 0.5e-5);
  CHECK(std::abs(cfyr30.right - 0.00194) <= 0.5e-5);
  const Limits cfyr35 = limits_at(cfyr, 0.61087);
  CHECK(std::abs(cfyr35.left - 2e-8) <= 0.5e-8);
  CHECK(cfyr35.right == 0.0);
  // 3.9: CYDAD "0.00023894 at 32 deg; 0.00039127 vs 0.00039124 at 35 deg".
  const Limits cydad32 = limits_at(cydad, 0.55851);
  CHECK(std::abs(cydad32.left - 0.00023894) <= 0.5e-8);
  CHECK(std::abs(cydad32.right - 0.00023894) <= 0.5e-8);
  const Limits cydad35 = limits_at(cydad, 0.61087);
  CHECK(std::abs(cydad35.left - 0.00039127) <= 0.5e-8);
  CHECK(std::abs(cydad35.right - 0.00039124) <= 0.5e-8);
  // 3.5 [C3]: CMMQ "-8.32736 from both sides" at 17 deg. The left limit is -8.327358 and the
  // right one -8.327382 (a jump of 2.4e-5, inside the single-precision bound above): the
  // statement holds to 3e-5, not to its sixth digit (dsn~aero-breakpoints~1).
  const Limits cmmq17 = limits_at(cmmq, 0.29671);
  CHECK(std::abs(cmmq17.left - -8.32736) <= 0.5e-5);
  CHECK(std::abs(cmmq17.right - -8.32736) <= 3e-5);
  CHECK(std::abs(cmmq17.right - -8.32738) <= 0.5e-5);
  // 4, "confirmed-as-printed oddities": steps of 1.3e-4 in CMLR at 50 deg and 1.5e-5 in CMNP
  // at 35 deg (two significant digits each).
  CHECK(std::abs(std::abs(limits_at(cmlr, 0.87266).jump()) - 1.3e-4) <= 0.05e-4);
  CHECK(std::abs(std::abs(limits_at(cmnp, 0.61087).jump()) - 1.5e-5) <= 0.05e-5);
  // 3.19: DCLB runs from -0.00006 at 0 deg to 0 at 11.9997 deg.
  CHECK(dclb(0.0) == -0.00006);
  CHECK(std::abs(dclb(0.209434)) <= 1e-11);
}

// [utest->req~aero-model~1]
// [utest->dsn~aero-corrections~1]
TEST_CASE("F-15 model: CYRB and CNRB vanish with zero slope at the edges of their windows",
          "[aircraft][aero][continuity]") {
  // 3.12 / 3.26: the bump is 1 at its peak and 0 at both ends of its interval.
  CHECK(quartic_bump(0.95993, 0.6108652, 1.5707963268, 0.95993) == Approx(1.0).epsilon(1e-15));
  CHECK(std::abs(quartic_bump(0.6108652, 0.6108652, 1.5707963268, 0.95993)) <= 1e-15);
  CHECK(std::abs(quartic_bump(1.5707963268, 0.6108652, 1.5707963268, 0.95993)) <= 1e-15);
  // Peaks: CYRB 0.164 at alpha = 55 deg, beta = +5 deg; CNRB 0.034 at 60 deg, +5 deg.
  CHECK(cyrb(0.95993, 0.087266) == Approx(0.164).epsilon(1e-12));
  CHECK(cnrb(1.0472, 0.087266) == Approx(0.034).epsilon(1e-12));
  // Just inside each edge the value is of the order of (distance)^2, i.e. continuous with the
  // zero outside ([C10]: with the bound -0.0872665 in guard and scaling; [C15]: the guard
  // bounds are the scaling interval's).
  constexpr double inside = 1e-6;
  for (const double r : {0.8, 1.2}) {
    CHECK(cyrb(r, -0.0872665 - inside) == 0.0);
    CHECK(std::abs(cyrb(r, -0.0872665 + inside)) <= 1e-9);
    CHECK(cyrb(r, 0.1745329 + inside) == 0.0);
    CHECK(std::abs(cyrb(r, 0.1745329 - inside)) <= 1e-9);
    CHECK(cnrb(r + 0.1, -0.174532 - inside) == 0.0);
    CHECK(std::abs(cnrb(r + 0.1, -0.174532 + inside)) <= 1e-9);
    CHECK(cnrb(r + 0.1, 0.34906 + inside) == 0.0);
    CHECK(std::abs(cnrb(r + 0.1, 0.34906 - inside)) <= 1e-9);
  }
  for (const double bs : {-0.05, 0.0, 0.087266, 0.15}) {
    CHECK(cyrb(0.6108652 - inside, bs) == 0.0);
    CHECK(std::abs(cyrb(0.6108652 + inside, bs)) <= 1e-9);
  }
  for (const double bs : {-0.1, 0.0, 0.087266, 0.3}) {
    CHECK(cnrb(0.69813 - inside, bs) == 0.0);
    CHECK(std::abs(cnrb(0.69813 + inside, bs)) <= 1e-9);
  }
  // [C15]: non-zero for -10 < beta < 10 deg too (Harrison's guard kept it only above 10 deg).
  CHECK(cnrb(R(60), Bs(4)) > 0.03);
  // [C10]: signed beta: zero at beta = -10 deg, non-zero at +4 deg.
  CHECK(cyrb(R(55), Bs(-10)) == 0.0);
  CHECK(cyrb(R(55), Bs(4)) > 0.15);
}
