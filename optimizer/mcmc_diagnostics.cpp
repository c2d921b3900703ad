#include "optimizer/mcmc_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dmls::optimizer {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Each chain (column) cut into its first and its last N/2 draws: twice the chains, half as long.
/// Halves that disagree reveal a chain still drifting, which whole-chain statistics would miss.
Eigen::MatrixXd split_chains(const Eigen::MatrixXd& draws) {
  const Eigen::Index half = draws.rows() / 2;
  Eigen::MatrixXd split(half, 2 * draws.cols());
  for (Eigen::Index c = 0; c < draws.cols(); ++c) {
    split.col(2 * c) = draws.col(c).head(half);
    split.col(2 * c + 1) = draws.col(c).tail(half);
  }
  return split;
}

/// The chains' means and unbiased variances.
struct ChainMoments {
  Eigen::VectorXd mean;
  Eigen::VectorXd variance;
};

ChainMoments moments(const Eigen::MatrixXd& chains) {
  const auto n = static_cast<double>(chains.rows());
  ChainMoments m{chains.colwise().mean().transpose(), Eigen::VectorXd(chains.cols())};
  for (Eigen::Index c = 0; c < chains.cols(); ++c) {
    m.variance(c) = (chains.col(c).array() - m.mean(c)).square().sum() / (n - 1.0);
  }
  return m;
}

/// Unbiased variance of the elements of v (0 for a single element).
double variance_of(const Eigen::VectorXd& v) {
  if (v.size() < 2) return 0.0;
  return (v.array() - v.mean()).square().sum() / static_cast<double>(v.size() - 1);
}

/// var⁺ of BDA3 eq. 11.3: the within variance plus the variance between the chains' means.
double pooled_variance(const ChainMoments& m, Eigen::Index draws_per_chain) {
  const auto n = static_cast<double>(draws_per_chain);
  return (n - 1.0) / n * m.variance.mean() + variance_of(m.mean);
}

/// The mean over the chains of the autocovariance at `lag` (divisor N, as Stan and BDA3 take it).
double mean_autocovariance(const Eigen::MatrixXd& chains, const Eigen::VectorXd& means,
                           Eigen::Index lag) {
  const Eigen::Index n = chains.rows();
  double sum = 0.0;
  for (Eigen::Index c = 0; c < chains.cols(); ++c) {
    const auto centred = chains.col(c).array() - means(c);
    sum += (centred.head(n - lag) * centred.tail(n - lag)).sum();
  }
  return sum / static_cast<double>(n) / static_cast<double>(chains.cols());
}

}  // namespace

double effective_sample_size(const Eigen::MatrixXd& draws) {
  if (draws.rows() < 4 || draws.cols() < 1) return kNaN;
  const Eigen::MatrixXd chains = split_chains(draws);
  const Eigen::Index n = chains.rows();
  const ChainMoments m = moments(chains);
  const double within = m.variance.mean();
  const double var_plus = pooled_variance(m, n);
  if (!(var_plus > 0.0)) return kNaN;
  const auto rho = [&](Eigen::Index lag) {
    return 1.0 - (within - mean_autocovariance(chains, m.mean, lag)) / var_plus;
  };

  // Stan's estimator (Stan Reference Manual, "Effective sample size"), step for step: the sum of
  // autocorrelations is cut where a pair of them first turns negative (Geyer 1992), and the pairs
  // are made non-increasing, which bounds the estimator's variance.
  std::vector<double> rho_hat(static_cast<std::size_t>(n) + 2, 0.0);
  rho_hat[0] = 1.0;
  double rho_even = 1.0;
  double rho_odd = rho(1);
  rho_hat[1] = rho_odd;
  Eigen::Index s = 1;
  while (s < n - 4 && rho_even + rho_odd > 0.0) {
    rho_even = rho(s + 1);
    rho_odd = rho(s + 2);
    if (rho_even + rho_odd >= 0.0) {
      rho_hat[static_cast<std::size_t>(s + 1)] = rho_even;
      rho_hat[static_cast<std::size_t>(s + 2)] = rho_odd;
    }
    s += 2;
  }
  const Eigen::Index max_s = s;
  // The positive even term past the cut improves the estimate (Stan's "improved estimate").
  if (rho_even > 0.0) rho_hat[static_cast<std::size_t>(max_s + 1)] = rho_even;
  for (Eigen::Index k = 1; k <= max_s - 3; k += 2) {
    const auto i = static_cast<std::size_t>(k);
    if (rho_hat[i + 1] + rho_hat[i + 2] > rho_hat[i - 1] + rho_hat[i]) {
      rho_hat[i + 1] = (rho_hat[i - 1] + rho_hat[i]) / 2.0;
      rho_hat[i + 2] = rho_hat[i + 1];
    }
  }
  double sum = 0.0;
  for (Eigen::Index k = 0; k <= max_s; ++k) sum += rho_hat[static_cast<std::size_t>(k)];
  const double tau = -1.0 + 2.0 * sum + rho_hat[static_cast<std::size_t>(max_s + 1)];
  const auto total = static_cast<double>(n * chains.cols());
  // Antithetic chains can make tau tiny; Stan caps the ESS at total · log10(total).
  return total / std::max(tau, 1.0 / std::log10(total));
}

double split_r_hat(const Eigen::MatrixXd& draws) {
  if (draws.rows() < 4 || draws.cols() < 1) return kNaN;
  const Eigen::MatrixXd chains = split_chains(draws);
  const ChainMoments m = moments(chains);
  return std::sqrt(pooled_variance(m, chains.rows()) / m.variance.mean());
}

}  // namespace dmls::optimizer
