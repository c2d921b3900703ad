#pragma once
// A calibrated parameter's prior: what is believed about it before the measurements are seen.
//
// A calibration's posterior is the prior times the likelihood of the measurements, so the prior is
// one factor of the density the sampler (mcmc.hpp) explores. Every prior here is truncated to the
// parameter's bounds, which are also the box the least-squares search (least_squares.hpp) and the
// sampler stay in: a parameter outside its physical range (an absorptivity above 1) is impossible,
// not merely unlikely.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace dmls::optimizer {

/// The shape of a prior within its bounds.
enum class PriorKind { uniform, normal, lognormal };

/// One parameter's prior. `mean` and `sd` are ignored by a uniform prior.
struct Prior {
  PriorKind kind = PriorKind::uniform;
  double lower = 0.0;  ///< bounds of the parameter: the support is truncated to them for every kind
  double upper = 1.0;
  double mean = 0.0;  ///< normal: of x; lognormal: of ln x (mu)
  double sd = 1.0;    ///< normal: of x; lognormal: of ln x (sigma)
};

/// The log density of x under the prior, up to a constant that does not depend on x; -infinity
/// outside [lower, upper] (and for NaN). The constant is that of the untruncated density: uniform
/// -ln(upper - lower), normal the N(mean, sd²) density, lognormal the density *in x*,
/// -ln x - ln(sd √(2π)) - (ln x - mean)² / (2 sd²), which already holds the 1/x Jacobian of
/// ln x, so a sampler moving in x needs no further correction. Throws std::invalid_argument for a
/// prior check_prior refuses.
double log_prior(const Prior& prior, double x);

/// The sum of the parameters' log priors (independent priors, one per element of theta), or
/// -infinity when any parameter is outside its bounds. Throws std::invalid_argument when the sizes
/// differ or a prior is refused by check_prior.
double log_prior(const std::vector<Prior>& priors, const Eigen::VectorXd& theta);

/// Throws std::invalid_argument, naming the problem, for a prior that cannot be a density:
/// non-finite or crossed bounds (lower >= upper), a non-finite mean or sd <= 0 for a normal or
/// lognormal prior, and a lognormal prior with lower < 0 (ln x is undefined there).
void check_prior(const Prior& prior);

/// "uniform", "normal", "lognormal".
std::string to_string(PriorKind kind);
/// The kind with this name (as to_string gives it). Throws std::invalid_argument for another name.
PriorKind prior_kind_from_name(const std::string& name);

}  // namespace dmls::optimizer
