// The coefficient blocks of the aerodynamic model's source section 3 (spec/aircraft.md), restated
// line by line.
// Each polynomial in one variable is written as its coefficients in ascending powers
// (c0 + c1 x + c2 x^2 + ..., a 0.0 where a power is absent); the mixed monomials follow as
// printed. Where the model source prints a monomial twice, both lines are kept.
#include "andi/aircraft/f15_aero_coefficients.hpp"

#include <array>
#include <cstddef>

namespace andi::aircraft::f15 {
namespace {

// sum_k c[k] x^k, by Horner's rule.
template <std::size_t N>
double power_series(double x, const std::array<double, N>& c) {
  double sum = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) sum = sum * x + c[k];
  return sum;
}

}  // namespace

// [impl->req~aero-model~1]
double epa02s(double beta_deg) {
  if (beta_deg <= -1.0) return -1.0;
  if (beta_deg >= 1.0) return 1.0;
  const double s = beta_deg + 1.0;
  return -1.0 + 1.5 * s * s - 0.5 * s * s * s;
}

// [impl->req~aero-model~1]
double epa02l(double beta_deg) {
  if (beta_deg <= -5.0) return -1.0;
  if (beta_deg >= 5.0) return 1.0;
  const double s = beta_deg + 5.0;
  return -1.0 + 0.06 * s * s - 0.004 * s * s * s;
}

// [impl->req~aero-model~1]
double cfzb(double R, double D) {
  static constexpr std::array<double, 5> r{-0.00369376, 3.78028702, 0.6921459, -5.0005867, 1.94478199};
  return power_series(R, r) + 0.40781955 * D + 0.10114579 * D * D;
}

// 3.3: CFX1 in C = CFZB/57.29578 (the fit's own scaling, not a unit conversion), CFX2 in R
// and D (its two printed constants both kept), blended by the smoothstep
// F2 = 3t^2 - 2t^3, t = (R - A1)/(A2 - A1), which the model source proves identical to the
// source's cubic hand-over functions F1 = 1 - F2 and F2.
// [impl->req~aero-model~1]
// [impl->dsn~aero-breakpoints~1]
double cfxb(double R, double D) {
  constexpr double A1 = 0.34906585;
  constexpr double A2 = 0.52359878;
  const auto cfx1 = [&] {
    static constexpr std::array<double, 5> c{0.01806821, 0.01556573, 498.96208868, -14451.56518396, 2132344.6184755};
    return power_series(cfzb(R, D) / 57.29578, c);
  };
  const auto cfx2 = [&] {
    static constexpr std::array<double, 5> r{0.0267297, -0.10646919, 5.39836337, -5.0086893, 1.34148193};
    return power_series(R, r) + 0.20978902 * D + 0.30604211 * D * D + 0.09833617;
  };
  if (R < A1) return cfx1();
  if (R > A2) return cfx2();
  const double t = (R - A1) / (A2 - A1);
  const double f2 = t * t * (3.0 - 2.0 * t);
  return cfx1() * (1.0 - f2) + cfx2() * f2;
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
double cmm1(double R, double D) {
  static constexpr std::array<double, 8> r{0.00501496, -0.08004901,  -1.03486675, -0.68580677,
                                           6.46858488, -10.15574108, 6.44350808,  -1.46175188};
  return power_series(R, r) + 0.24050902 * R * D - 0.42629958 * D - 0.03337449 * D * D - 0.53951733 * D * D * D;
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
// [impl->dsn~aero-breakpoints~1]
double cmmq(double R) {
  if (R <= 0.25307) {
    static constexpr std::array<double, 10> r{-3.8386262,         13.54661297,       402.53011559,     -6660.95327122,
                                              -62257.89908743,    261526.10242329,   2177190.33155227, -703575.13709062,
                                              -20725000.34643054, -27829700.53333645};
    return power_series(R, r);
  }
  if (R < 0.29671) {
    static constexpr std::array<double, 4> d{-8.4926528931, -2705.3000488281, 123801.5, -1414377.0};
    return power_series(R - 0.2530699968, d);
  }
  static constexpr std::array<double, 7> r{47.24676075,  -709.60757056,  3359.08807193, -7565.32017266,
                                           8695.1858091, -4891.77183313, 1061.55915089};
  return power_series(R, r);
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
double cfy1(double R, double B, double D) {
  static constexpr std::array<double, 7> r{-0.05060386, -0.12342073, 1.04501136, -0.17239516,
                                           -2.90979277, 3.06782935,  -0.88422116};
  return power_series(R, r) - 0.06578812 * R * B - 0.71521988 * B - 0.00000475273 * B * B - 0.04856168 * R * D -
         0.05943607 * B * D + 0.02018534 * D;
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-breakpoints~1]
double cfyp(double R) {
  if (R < 0.52359998) {
    static constexpr std::array<double, 10> r{0.014606188,    2.52405055,     -5.02687473,    -106.43222962,
                                              256.80215423,   1256.39636248,  -3887.92878173, -2863.16083460,
                                              17382.72226362, -13731.65408408};
    return power_series(R, r);
  }
  if (R <= 0.610865) {
    static constexpr std::array<double, 4> d{0.00236511, 0.52044678, -12.8597002, 75.46138};
    return power_series(R - 0.52359998, d);
  }
  return 0.0;
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
// [impl->dsn~aero-breakpoints~1]
double cfyr(double R) {
  if (R < -0.06981) return 0.35;
  if (R < 0.0) {
    const double d = R + 0.06981;
    return 0.34999999 + 35.4012413 * d * d - 493.33441162 * d * d * d;
  }
  if (R <= 0.523599) {
    static constexpr std::array<double, 8> r{0.35468605,    -2.26998141,     51.82178387,    -718.55069823,
                                             4570.00492172, -14471.88028351, 22026.58930662, -12795.99029404};
    return power_series(R, r);
  }
  if (R <= 0.61087) {
    static constexpr std::array<double, 4> d{0.00193787, 1.78332495, -41.63198853, 239.97909546};
    return power_series(R - 0.52359903, d);
  }
  return 0.0;
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
// [impl->dsn~aero-breakpoints~1]
double cydad(double R) {
  if (R < 0.55851) {
    static constexpr std::array<double, 9> r{-0.00020812, 0.00062122, 0.00260729,  0.00745739, -0.0365611,
                                             -0.04532683, 0.20674845, -0.13264434, -0.00193383};
    return power_series(R, r);
  }
  if (R < 0.61087) {
    static constexpr std::array<double, 4> d{0.00023894, 0.00195121, 0.02459273, -0.1202244};
    return power_series(R - 0.55851001, d);
  }
  static constexpr std::array<double, 10> r{0.27681285, -2.02305395, 6.01180715, -9.24292188, 7.59857819,
                                            -2.8565527, 0.0,         0.25460503, 0.0,         -0.01819815};
  return power_series(R, r);
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
double cydrd(double R, double U) {
  static constexpr std::array<double, 8> r{0.00310199,  0.00119963, 0.02806933,  -0.12408447,
                                           -0.12032121, 0.79150279, -0.86544347, 0.27845115};
  return power_series(R, r) + 0.00122999 * R * U + 0.00145943 * U - 0.01211427 * U * U + 0.00977937 * U * U * U;
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
double cydtd(double R, double D) {
  static constexpr std::array<double, 9> r{-0.00157745, -0.0020881,  0.00557239, -0.00139886, 0.04956247,
                                           -0.0135353,  -0.11552397, 0.11443452, -0.03072189};
  static constexpr std::array<double, 6> d{0.0, -0.00081776, 0.00404354, 0.00212189, 0.00655063, 0.03341584};
  const double R2 = R * R;
  const double D2 = D * D;
  return power_series(R, r) - 0.01061113 * R2 * R * D - 0.00010529 * R2 * D2 - 0.00572463 * R * D2 +
         0.01885361 * R2 * D - 0.01412258 * R * D2 * D + power_series(D, d);
}

// [impl->req~aero-model~1]
double quartic_bump(double x, double x1, double x2, double x_peak) {
  const double xi = (2.0 * x - (x1 + x2)) / (x2 - x1);
  const double zeta = (2.0 * x_peak - (x1 + x2)) / (x2 - x1);
  const double xi2m1 = xi * xi - 1.0;
  const double zeta2m1 = zeta * zeta - 1.0;
  return (5.0 * zeta * zeta - 4.0 * zeta * xi - 1.0) * xi2m1 * xi2m1 / (zeta2m1 * zeta2m1 * zeta2m1);
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
double cyrb(double R, double Bs) {
  constexpr double R_low = 0.6108652;
  constexpr double half_pi = 1.5707963268;  // the source's 90 deg / K, as printed
  constexpr double B_low = -0.0872665;
  constexpr double B_high = 0.1745329;
  if (R < R_low) return 0.0;
  if (Bs < B_low || Bs > B_high) return 0.0;
  return 0.164 * quartic_bump(R, R_low, half_pi, 0.95993) * quartic_bump(Bs, B_low, B_high, 0.087266);
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
double cml1(double R, double B) {
  static constexpr std::array<double, 8> r{-0.00238235, -0.04616235, 0.10553168,  0.10541585,
                                           -0.40254765, 0.32530491,  -0.08496121, 0.00112288};
  return power_series(R, r) - 0.05940477 * B * R - 0.07356236 * B - 0.00550119 * B * B + 0.00326191 * B * B * B;
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-breakpoints~1]
double cmlp(double R) {
  if (R < 0.29671) {
    static constexpr std::array<double, 9> r{-0.24963201,  -0.03106297,    0.12430631,     -8.95274618,  100.33109929,
                                             275.70069578, -1178.83425699, -2102.66811522, 2274.89785551};
    return power_series(R, r);
  }
  if (R < 0.34907) {
    static constexpr std::array<double, 4> d{-0.1635261, -3.77847099, 147.47639465, -1295.94799805};
    return power_series(R - 0.29671001, d);
  }
  static constexpr std::array<double, 6> r{-1.37120291, 7.06112182, -13.57010422, 11.21323850, -4.26789425, 0.6237381};
  return power_series(R, r);
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-breakpoints~1]
double cmlr(double R) {
  if (R < 0.7854) {
    static constexpr std::array<double, 9> r{0.03515391,  0.59296381,   2.27456302,    -3.8097803,  -45.83162842,
                                             55.31669213, 194.29237485, -393.22969953, 192.20860739};
    return power_series(R, r);
  }
  if (R <= 0.87266) {
    static constexpr std::array<double, 4> d{0.0925579071, -0.6000000238, 1.3515939713, 29.0733299255};
    return power_series(R - 0.7853999734, d);
  }
  static constexpr std::array<double, 10> r{-311.126041,   1457.23391042, -2680.19461944, 2361.44914738,
                                            -893.83567263, 0.0,           68.23501924,    0.0,
                                            0.0,           -1.72572994};
  return power_series(R, r);
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
double cldad(double R, double D) {
  static constexpr std::array<double, 8> r{0.00057626, 0.00038479,  -0.00502091, 0.00161407,
                                           0.02268829, -0.03935269, 0.02472827,  -0.00543345};
  return power_series(R, r) + 0.0000007520348 * D * R + 0.000000390773 * D;
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
double cldrd(double R, double U) {
  static constexpr std::array<double, 8> r{0.00013713, -0.00035439, -0.00227912, 0.00742636,
                                           0.00991839, -0.04711846, 0.046124,    -0.01379021};
  return power_series(R, r) + 0.00003678685 * U * R + 0.00001043751 * U - 0.00015866 * U * U + 0.00016133 * U * U * U;
}

// [impl->req~aero-model~1]
double cldtd(double R, double D) {
  static constexpr std::array<double, 9> r{0.00066663, 0.00074174,  0.00285735, -0.02030692, -0.00352997,
                                           0.0997962,  -0.14591227, 0.08282004, -0.0168667};
  static constexpr std::array<double, 6> d{0.0, -0.00034325, 0.00033433, 0.00800183, -0.00555986, -0.01841172};
  const double R2 = R * R;
  const double D2 = D * D;
  return power_series(R, r) + 0.00306142 * R2 * R * D - 0.00110266 * R2 * D2 + 0.00088031 * R * D2 -
         0.00432594 * R2 * D - 0.00720141 * R * D2 * D + power_series(D, d);
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-breakpoints~1]
double dclb(double R) {
  if (R < 0.0) return -0.00006;
  if (R <= 0.209434) return -0.00006 + 0.0041035078 * R * R - 0.0130618699 * R * R * R;
  return 0.0;
}

// [impl->req~aero-model~1]
double cmn1(double R, double B, double D) {
  static constexpr std::array<double, 10> r{0.01441512,  0.02242944, -0.30472558, 0.14475549, 0.93140112,
                                            -1.52168677, 0.90743413, -0.16510989, -0.0461968, 0.01754292};
  const double R2 = R * R;
  return power_series(R, r) - 0.17553807 * R * B + 0.15415649 * R * B * D + 0.14829547 * R2 * B * B -
         0.11605031 * R2 * B * D - 0.06290678 * R2 * D * D - 0.01404857 * R2 * D * D + 0.07225609 * B -
         0.08567087 * B * B + 0.01184674 * B * B * B - 0.00519152 * R * D + 0.03865177 * B * D + 0.00062918 * D;
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
double cndrd(double R, double Bs, double U, double D) {
  static constexpr std::array<double, 9> r{-0.00153402, 0.00184982, -0.0068693, 0.01772037, 0.03263787,
                                           -0.15157163, 0.18562888, -0.0966163, 0.01859168};
  return power_series(R, r) + 0.0002587 * R * D - 0.00018546 * R * D * Bs - 0.00000517304 * Bs - 0.00102718 * R * Bs -
         0.0000689379 * Bs * D - 0.00040536 * Bs * U - 0.00000480484 * D * U - 0.00041786 * R * U + 0.0000461872 * Bs +
         0.00434094 * Bs * Bs - 0.00490777 * Bs * Bs * Bs + 0.000005157867 * U + 0.00225169 * U * U -
         0.00208072 * U * U * U;
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-breakpoints~1]
double cmnp(double R) {
  if (R < 0.55851) {
    static constexpr std::array<double, 10> r{-0.00635409,    -1.14153932,   2.82119027,    54.4739579,
                                              -140.89527667,  -676.73746128, 2059.18263976, 1579.41664748,
                                              -8933.08535712, 6806.54761267};
    return power_series(R, r);
  }
  if (R <= 0.61087) {
    static constexpr std::array<double, 4> d{-0.07023239, 1.085815, 8.852651, -192.6093};
    return power_series(R - 0.55851, d);
  }
  static constexpr std::array<double, 10> r{-71.03693533, 491.32506715, -1388.11177979, 2033.48621905, -1590.91322362,
                                            567.38432316, 0.0,          -44.97702536,   0.0,           2.8140669};
  return power_series(R, r);
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-breakpoints~1]
double cmnr(double R) {
  if (R <= -0.069813) return -0.2805;
  if (R < 0.0) {
    const double d = R + 0.0698129982;
    return -0.2804999948 + 35.9903717041 * d * d - 516.1574707031 * d * d * d;
  }
  if (R <= 0.78539801) {
    static constexpr std::array<double, 8> r{-0.28071511,   -2.52183924,    68.90860031,   -573.23100511,
                                             2009.08725005, -3385.15675307, 2730.49473149, -848.12322034};
    return power_series(R, r);
  }
  if (R < 0.95993102) {
    static constexpr std::array<double, 4> d{-0.1096954, 0.52893072, -6.09109497, 17.47834015};
    return power_series(R - 0.78539801, d);
  }
  return -0.11;
}

// [impl->req~aero-model~1]
double cndtd(double R, double D) {
  static constexpr std::array<double, 7> r{0.00058286, 0.0007341,   -0.00746113, -0.00685223,
                                           0.03277271, -0.02791456, 0.00732915};
  return power_series(R, r) + 0.00120456 * R * D - 0.00168102 * D + 0.0006462 * D * D;
}

// [impl->req~aero-model~1]
double cndad(double R, double A_deg) {
  static constexpr std::array<double, 7> r{0.00008228887, -0.00014015, -0.0013493, 0.00020487,
                                           0.00561241,    -0.00634392, 0.00193323};
  return power_series(R, r) - 2.05815e-17 * R * A_deg + 3.794816e-17 * A_deg * A_deg * A_deg;
}

// [impl->req~aero-model~1]
// [impl->dsn~aero-corrections~1]
double cnrb(double R, double Bs) {
  constexpr double R_low = 0.69813;
  constexpr double half_pi = 1.5707963268;  // the source's 90 deg / K, as printed
  constexpr double B_low = -0.174532;
  constexpr double B_high = 0.34906;
  if (R < R_low) return 0.0;
  if (Bs < B_low || Bs > B_high) return 0.0;
  return 0.034 * quartic_bump(R, R_low, half_pi, 1.0472) * quartic_bump(Bs, B_low, B_high, 0.087266);
}

}  // namespace andi::aircraft::f15
