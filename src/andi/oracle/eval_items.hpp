#pragma once
// Internal to the registry: the lists of items by part of the paper (one function per file of
// eval_items_*.cpp, joined by eval_items()), and the helpers their vector generators share.
// To add an item: write an EvalItem in the list of its part (or a new add_*_items() here and in
// eval_items.cpp), with its inputs, outputs, evaluate and vectors, then
// `andi eval <item> --make-vectors > golden/vectors/<item>.json`.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <vector>

#include "andi/design/reference_model.hpp"
#include "andi/nn/shl_network.hpp"
#include "andi/oracle/eval_registry.hpp"

namespace andi::oracle::detail {

void add_network_items(std::vector<EvalItem>& items);  // Section III: eq10, eq13
void add_design_items(
    std::vector<EvalItem>& items);  // Section IV and VI.A: eq14, eq23, eq30, eq32, eq33, eq36, eq73, eq74
void add_stability_items(std::vector<EvalItem>& items);      // Section IV.D: thm1
void add_aircraft_items(std::vector<EvalItem>& items);       // the F-15 truth: atmosphere, aero-buildup, fig3
void add_flightcontrol_items(std::vector<EvalItem>& items);  // the F-15 controller: eq64, eq65, eq68, eq70

// The tolerances of dsn~conform-tolerance~1, each with its reason: arithmetic (a few hundred
// flops of O(1..100) numbers, exp, sin, sqrt), linear algebra (backward-stable small dense solves:
// eq30, eq68) and Lyapunov (backward-stable Lyapunov solves, the condition bound measured per
// vector: eq14, eq32, eq36, thm1).
VectorTolerance arithmetic_tolerance();
VectorTolerance linear_algebra_tolerance();
VectorTolerance lyapunov_tolerance();

// JSON of a vector (array) and of a matrix (array of rows), the registry's input format.
nlohmann::json json_vector(const Eigen::VectorXd& v);
nlohmann::json json_matrix(const Eigen::MatrixXd& M);

// Generator helpers (all draws from the one seeded generator of the item).
// Entries uniform in [-scale, scale].
Eigen::MatrixXd uniform_matrix(nn::SeededUniform& draw, Eigen::Index rows, Eigen::Index cols, double scale);
// An integer uniform in [lo, hi].
Eigen::Index uniform_size(nn::SeededUniform& draw, Eigen::Index lo, Eigen::Index hi);
// A symmetric positive definite matrix: G G^T / n + floor I with G uniform in [-scale, scale].
Eigen::MatrixXd spd_matrix(nn::SeededUniform& draw, Eigen::Index n, double scale, double floor);
// A Hurwitz channel polynomial of order r (the a_i1..a_ir of eq25): the product of r factors
// (s + p_k) with real p_k in [lo, hi], or for r >= 2 with a complex pair of damping ratio >= 0.2.
Eigen::VectorXd hurwitz_channel(nn::SeededUniform& draw, Eigen::Index order, double lo, double hi);
// A list of m channels with orders in 1..max_order, as the vector_list input of the items.
nlohmann::json random_channels(nn::SeededUniform& draw, Eigen::Index m, Eigen::Index max_order);
// The reference model (eq24, eq25) of a channel list.
design::ReferenceModel reference_model_of(const nlohmann::json& channels);
// The channels' total order r_t.
Eigen::Index total_order(const nlohmann::json& channels);

}  // namespace andi::oracle::detail
