// Cost of one network step of the F-15 size (Table 1: n1 = 23, n2 = 10, n3 = 1): the output
// (eq10) and the weight update (eq13, forward Euler at 100 Hz), as the controller runs it.
#include <benchmark/benchmark.h>

#include "andi/nn/shl_network.hpp"
#include "andi/nn/weight_laws.hpp"

namespace {

void BM_NetworkStep(benchmark::State& state) {
  using namespace andi::nn;
  const auto n1 = state.range(0), n2 = state.range(1), n3 = state.range(2);
  const Eigen::VectorXd a = draw_activation_potentials(n2, 1);
  const ShlWeights initial = initial_weights(n1, n2, n3, 2, 0.1);
  const AdaptationGains gains = AdaptationGains::scalar(n1, n2, 5.0, 4.0, 0.1, 0.1);
  ShlWeights w = initial;
  Eigen::VectorXd mu = Eigen::VectorXd::LinSpaced(n1 + 1, -1.0, 1.0);
  mu(0) = 1.0;
  const Eigen::RowVectorXd r = Eigen::RowVectorXd::Constant(n3, 0.01);
  // The controller's in-place forms, with storage kept from step to step (dsn~frame-no-heap~1).
  NetworkEvaluation e;
  WeightLawWorkspace workspace;
  WeightRates rates;
  for (auto _ : state) {
    evaluate_into(a, w, mu, e);
    benchmark::DoNotOptimize(e.nu_ad.data());
    weight_rates_into(mu, e, r, w, initial, gains, workspace, rates);
    euler_step_in_place(w, rates, 0.01);
  }
  state.SetLabel("forward + eq13 update");
}
BENCHMARK(BM_NetworkStep)->Args({23, 10, 1})->Args({23, 10, 3});

}  // namespace
