#pragma once
// dsn~adaptive-loop-gain-limit~1: the output-feedback adaptive loop of one channel, linearised
// about small weights. The NN's output layer integrates the training signal,
// nu_ad_dot = -c Ehat^T P B with c = Gamma_w |sigmabar|^2 (eq13, eq10); the observer error
// carries nu_ad (eq35, Etilde_dot = (A - F C) Etilde + B nu_ad with Delta frozen) and Ehat sees
// it through F C Etilde (eq33 with z = C E). The loop is stable only for c below a limit
// that the observer gain sets; this computes that limit.
#include <Eigen/Dense>

#include "andi/design/linear_design.hpp"

namespace andi::design {

// The loop matrix of channel i for a loop gain c: states (Ehat_i, Etilde_i, nu_ad_i),
// [[A_Mi, F_i c_i, 0], [0, A_i - F_i c_i, B_i], [-c (P B)_i^T, 0, 0]].
Eigen::MatrixXd adaptive_loop_matrix(const LinearDesign& design, Eigen::Index channel, double c);

// The largest c for which the loop matrix is Hurwitz (bisection to a relative 1e-6 on the
// largest real part of its eigenvalues); +infinity if it stays Hurwitz up to c = 1e9.
double adaptive_loop_gain_limit(const LinearDesign& design, Eigen::Index channel);

// The loop gain of a network of n2 hidden neurons with output gain Gamma_w when every sigmoid
// sits at one half (small V-hat^T mu): c = Gamma_w (1 + n2/4); its bound for any sigmoid values
// is Gamma_w (1 + n2).
double network_loop_gain_at_rest(double gamma_w, Eigen::Index n2);

}  // namespace andi::design
