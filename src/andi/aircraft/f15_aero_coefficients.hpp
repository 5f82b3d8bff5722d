#pragma once
// Every coefficient function of the public F-15B aerodynamic model (AFIT/GAE/ENY/90D-16 after
// Baumann 1989; its source and the source's section numbers: spec/aircraft.md), in the model
// source's own variables and units, with the [C#] corrections of source section 4
// (req~aero-model~1, dsn~aero-corrections~1). The number before each declaration below is the
// function's source section (the list of req~aero-model~1), the [C#] after it the corrections
// that apply (dsn~aero-corrections~1):
//
//   R  = alpha, signed, rad           B  = |beta|, rad        Bs = beta, signed, rad
//   D  = delta_s, signed, rad         U  = |delta_r|, rad     A  = |delta_a|, deg (CNDAD only)
//   beta_deg: sideslip in deg (EPA02S, EPA02L only)
//
// The branch constants are compared with R exactly as the model source prints them
// (dsn~aero-breakpoints~1). No argument is clamped here: these are the bare fits, valid in the
// domain of req~aero-validity~1; f15_aero.hpp clamps before calling them.
// Results: coefficients, or per unit nondimensional rate (CMMQ, CMLP, CMLR, CFYP, CFYR, CMNP,
// CMNR), or per degree of the surface or of beta (CYDAD, CLDAD, CNDAD, CYDRD, CLDRD, CNDRD,
// CYDTD, CLDTD, CNDTD, DCLB, DCNB) as source section 1.4 states (req~aero-model~1).

namespace andi::aircraft::f15 {

// 3.1 sign-smoothing multipliers, beta in deg: C1 smoothsteps from -1 to +1 over +-1 deg
// (EPA02S: rolling and yawing moments) and +-5 deg (EPA02L: side force).
double epa02s(double beta_deg);
double epa02l(double beta_deg);

// Longitudinal.
double cfzb(double R, double D);  // 3.2 lift coefficient, stability axes
double cfxb(double R, double D);  // 3.3 drag coefficient, stability axes (CFX1/CFX2 blend)
double cmm1(double R, double D);  // 3.4 basic pitching moment [C1, C2]
double cmmq(double R);            // 3.5 pitch damping, thesis three-branch form [C3, C16]

// Side force.
double cfy1(double R, double B, double D);  // 3.6 basic side force before EPA02L [C4]
double cfyp(double R);                      // 3.7 per unit pb
double cfyr(double R);                      // 3.8 per unit rb [C5, C6]
double cydad(double R);                     // 3.9 per deg aileron [C7]
double cydrd(double R, double U);           // 3.10 per deg rudder [C8]
double cydtd(double R, double D);           // 3.11 per deg differential tail [C9]
double cyrb(double R, double Bs);           // 3.12 asymmetric high-alpha side force [C10]

// Rolling moment.
double cml1(double R, double B);   // 3.13 basic rolling moment before EPA02S [C11]
double cmlp(double R);             // 3.14 roll damping, per unit pb
double cmlr(double R);             // 3.15 per unit rb
double cldad(double R, double D);  // 3.16 per deg aileron [C12]
double cldrd(double R, double U);  // 3.17 per deg rudder [C8, C13]
double cldtd(double R, double D);  // 3.18 per deg differential tail
double dclb(double R);             // 3.19 two-place canopy, per deg beta

// Yawing moment.
double cmn1(double R, double B, double D);              // 3.20 basic yawing moment before EPA02S
double cndrd(double R, double Bs, double U, double D);  // 3.21 per deg rudder [C14]
double cmnp(double R);                                  // 3.22 per unit pb
double cmnr(double R);                                  // 3.23 yaw damping, per unit rb
double cndtd(double R, double D);                       // 3.24 per deg differential tail
double cndad(double R, double A_deg);                   // 3.25 per deg aileron, A = |delta_a| in deg
double cnrb(double R, double Bs);                       // 3.26 asymmetric high-alpha yawing moment [C15]
// 3.27 two-place canopy, per deg beta.
inline constexpr double dcnb_per_deg = -2.5e-4;

// 3.12: the compact-support quartic bump used by CYRB and CNRB: 1 (with zero slope) at
// x = x_peak, 0 with zero slope at x = x1 and x = x2.
double quartic_bump(double x, double x1, double x2, double x_peak);

}  // namespace andi::aircraft::f15
