#pragma once
// Sampling a calibration's posterior: adaptive Metropolis from several chains.
//
// The least-squares covariance (least_squares.hpp) describes the posterior only where the model
// is nearly linear in its parameters and the prior is flat; a melt-pool model is neither far from
// its best fit, and a truncated prior can cut the posterior off. Draws from the posterior itself
// give its mean, covariance and quantiles without that approximation. Adaptive Metropolis tunes
// its Gaussian proposal to the posterior's own shape, so strongly correlated parameters (an
// absorptivity traded against a conductivity) do not need a hand-tuned proposal.

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace dmls::optimizer {

/// The log of an unnormalised posterior density; -infinity outside the support (NaN is taken as
/// -infinity).
using LogDensity = std::function<double(const Eigen::VectorXd&)>;

/// How long to run and from what proposal.
struct McmcOptions {
  int chains = 4;
  /// Per chain, discarded; the proposal adapts here only (0: no adaptation, the initial
  /// proposal throughout).
  int burn_in = 2000;
  int samples = 5000;  ///< kept per chain, after thinning (at least 4: R-hat splits each chain)
  int thin = 1;        ///< every thin-th post-burn-in state is kept
  unsigned long seed = 1;
  /// The proposal's covariance before adaptation; empty: (box width / 10)² on the diagonal, which
  /// needs the bounds. A least-squares covariance (scaled by 2.38² / d) is a far better start
  /// when the posterior is much narrower than the box.
  Eigen::MatrixXd initial_covariance{};
  /// The support's box; empty: unbounded. A proposal outside it is rejected without evaluating the
  /// density.
  Eigen::VectorXd lower{};
  Eigen::VectorXd upper{};
};

/// The kept draws and what they say about the posterior.
struct McmcResult {
  /// The kept draws of every chain, chain after chain (draws_per_chain rows each), one row per
  /// draw.
  Eigen::MatrixXd samples{};
  Eigen::VectorXd log_density{};  ///< at each row of samples
  int chains = 0;
  int draws_per_chain = 0;
  std::vector<double> acceptance{};  ///< per chain, over the post-burn-in proposals
  /// Per chain, the proposal covariance used after burn-in (the adapted one).
  std::vector<Eigen::MatrixXd> proposal_covariance{};
  Eigen::VectorXd mean{};
  Eigen::MatrixXd covariance{};  ///< sample covariance (divisor N - 1) over all kept draws
  Eigen::MatrixXd correlation{};
  /// Per parameter, over all chains: Stan's method on the split chains with Geyer's initial
  /// monotone sequence (mcmc_diagnostics.hpp).
  Eigen::VectorXd effective_sample_size{};
  Eigen::VectorXd r_hat{};  ///< split-R-hat per parameter (BDA3; mcmc_diagnostics.hpp)

  /// The p-quantile of each parameter over all kept draws (linear interpolation between order
  /// statistics, R's type 7). Throws std::invalid_argument for p outside [0, 1] or no draws.
  Eigen::VectorXd quantile(double p) const;
};

/// Adaptive Metropolis (Haario, Saksman & Tamminen 2001, Bernoulli 7:223-242), one chain per start,
/// run one after the other in start order (so the result does not depend on threads, and
/// log_density need not be thread-safe). Chain c draws from its own gsl_rng_mt19937 seeded from
/// (seed, c). Proposal: x' = x + L z with z ~ N(0, I) and L Lᵀ the proposal covariance: the initial
/// one for the first max(burn_in / 10, d + 1) steps, then (2.38² / d) (Cov(x_0 ... x_t) + ε
/// diag(C_0)) with ε = 1e-4 and C_0 the initial covariance, updated at every burn-in step; fixed
/// after the burn-in, so the kept chain is a time-homogeneous Metropolis chain with the posterior
/// as its invariant distribution. Starts should be over-dispersed relative to the posterior, so
/// that R-hat can see chains that have not mixed. Throws std::invalid_argument for chains !=
/// starts.size(), counts out of range (chains, samples, thin < 1; samples < 4; burn_in < 0), starts
/// of different sizes, bounds or an initial covariance of another dimension (or not symmetric
/// positive definite), no bounds and no initial covariance, or a start outside the bounds or of
/// density -infinity.
McmcResult sample_posterior(const LogDensity& log_density,
                            const std::vector<Eigen::VectorXd>& starts, const McmcOptions& options);

}  // namespace dmls::optimizer
