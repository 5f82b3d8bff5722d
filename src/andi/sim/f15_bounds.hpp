#pragma once
// `andi bounds sim1|sim2`: Theorem 1 per F-15 channel (dsn~eq37-per-channel~1) beside the error
// norms the closed loop reaches (req~bounds-report~1). The F-15 has no known ideal weights, so
// the constants come from the run itself (dsn~bounds-f15-constants~1): per channel, the ideal
// weights are fitted to the run's (mu, Delta) samples with V fixed to the controller's V0, eps_m
// is the fit's largest residual over the samples, D is the box of the run's NN inputs, and the
// theorem's conditions and radii follow from those, in closed form and by Ipopt.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "andi/design/linear_design.hpp"
#include "andi/nn/weight_laws.hpp"
#include "andi/sim/bounds_case.hpp"
#include "andi/sim/f15_run.hpp"
#include "andi/stability/design_search.hpp"
#include "andi/stability/theorem1.hpp"
#include "andi/stability/worst_case.hpp"

namespace andi::sim {

// The output layer W that fits targets ~ W^T sigmabar(V^T mu) in least squares over the samples,
// V fixed (dsn~bounds-f15-constants~1): a linear problem, solved by a complete orthogonal
// decomposition (the minimum-norm W when the hidden outputs are collinear over the samples).
struct OutputLayerFit {
  nn::ShlWeights weights;     // V as given, W the fit ((n2+1) x 1)
  double max_residual = 0.0;  // max over the samples of |target - W^T sigmabar|: eps_m's lower bound
  double rms_residual = 0.0;
  double rms_target = 0.0;
  Eigen::Index rank = 0;  // numerical rank of the samples' hidden-layer matrix
};
OutputLayerFit fit_output_layer(const Eigen::VectorXd& activation_potentials, const Eigen::MatrixXd& V,
                                const std::vector<Eigen::VectorXd>& mu, const std::vector<double>& target);

// The samples of one channel, frame by frame, over the analysed window.
struct F15ChannelSamples {
  std::vector<Eigen::VectorXd> mu;       // the NN input (n1 + 1 entries, first the bias)
  std::vector<double> Delta;             // the true inversion error of the channel
  std::vector<Eigen::VectorXd> E;        // E_i = y_M,i - ybar_i (r_i entries)
  std::vector<Eigen::VectorXd> E_tilde;  // E_i - Ehat_i
  std::vector<nn::ShlWeights> estimate;  // What, Vhat at the frame
  std::vector<Eigen::VectorXd> y_M;      // the channel's reference state
  std::vector<Eigen::VectorXd> ybar;     // the channel's output and its derivatives
};

// One run's samples: per channel, the controller's network and the channel's own linear design.
struct F15RunSamples {
  F15RunOptions options;
  double window_end_s = 0.0;      // last sample time
  double max_abs_beta_deg = 0.0;  // over the window
  std::array<F15ChannelSamples, 3> channels;
  std::array<nn::AdaptiveElement, 3> networks;
  std::vector<design::LinearDesign> designs;  // one channel each, 3 (dsn~eq37-per-channel~1)
  double observer_speed = 0.0;                // the controller's k_obs (dsn~eq33-observer-gain~1)
  // The replay check: the largest |nu_ad| difference between the controller's frame and the
  // networks replayed from the reconstructed mu (relative to 1 + |nu_ad|).
  double replay_gap = 0.0;
};

// Flies the case and records every frame with t <= until_s (the whole run when until_s <= 0).
// The NN inputs and weight estimates are replayed beside the controller from the logged
// measurements and effective controls; throws andi::Error when the replay departs from the
// controller's nu_ad, so the samples are the controller's own.
F15RunSamples f15_run_samples(const F15RunOptions& options, double until_s);

// The channel's Theorem 1 with the fitted constants.
struct F15ChannelBounds {
  std::string channel;
  Eigen::Index order = 0;
  std::size_t samples = 0;
  OutputLayerFit fit;
  stability::InputBox domain;         // D: the box of the NN inputs (input scale 1)
  double mu_max = 0.0;                // the largest ||mu|| over D's corners
  double W_star = 0.0, V_star = 0.0;  // ||W*||_F, ||V*||_F = ||V0||_F
  stability::Theorem1Inputs inputs;   // closed-form constants
  stability::DomainRadius radius;     // eq39 from the box of the channel's outputs
  bool R_from_domain = false;         // false: R is the run's sup ||zeta|| (no ball inside D)
  stability::Theorem1Report theorem;
  std::optional<stability::ResidualWorstCase> worst;  // Ipopt, when asked
  std::optional<stability::Theorem1Report> theorem_ipopt;
  // The quadratic-form design search of dsn~thm1-design-search~1 on the channel, with the
  // closed-form constants above held fixed (dsn~bounds-f15-design-search~1): when asked and the
  // channel is not obstructed (stability::quadratic_form_obstructed).
  bool quadratic_form_obstructed = false;
  std::optional<stability::DesignSearchResult> design_search;
  double sup_E = 0.0, sup_E_tilde = 0.0, sup_Z_tilde = 0.0, sup_zeta = 0.0;
};

// What f15_channel_bounds computes beyond the closed forms.
struct F15ChannelAnalysis {
  int ipopt_starts = 0;        // gamma1, gamma2, alpha2 by Ipopt over D and ||Ztilde||_F <= R (0: not computed)
  bool design_search = false;  // the quadratic-form design search where one can succeed (its own 6 starts)
};

// Assembles the theorem for channel i of the samples (dsn~bounds-f15-constants~1), and what
// `analysis` asks for beside it (dsn~bounds-f15-design-search~1).
F15ChannelBounds f15_channel_bounds(const F15RunSamples& samples, std::size_t channel,
                                    const F15ChannelAnalysis& analysis);

struct F15BoundsOptions {
  F15Case scenario = F15Case::sim2;
  // The window's end (s); negative: the case's default (sim1: the doublet's reversal, before the
  // lateral departure of dsn~sim1-lateral-margin~1; sim2: the whole run).
  double until_s = -1.0;
  int ipopt_starts = 2;  // 0: closed forms only (no Ipopt worst cases and no design search)
};

BoundsReport f15_bounds_report(const F15BoundsOptions& options);

}  // namespace andi::sim
