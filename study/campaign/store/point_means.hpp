#pragma once
// A point's response over its replicates: mean, sample standard deviation, standard error, count.
//
// Every (point, replicate) is a record of its own; what a surrogate is fitted to, what points.csv
// shows and what a verification is judged by is each point's mean with its standard error. This
// is the one place those statistics are computed.

#include <Eigen/Core>
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "campaign/store/campaign_store.hpp"

namespace dmls::campaign {

/// The spread of one point's replicate values of one response.
struct ReplicateSpread {
  int n = 0;          ///< finite values
  double mean = NAN;  ///< NaN without values
  double sd = NAN;    ///< sample standard deviation (n - 1 in the denominator); NaN for n < 2
  double se = NAN;    ///< sd / sqrt(n): the standard error of the mean; NaN for n < 2
};

/// The spread of the finite values among `values`.
ReplicateSpread spread_of(const std::vector<double>& values);

/// The values of response `response` of every successful record, gathered by point id.
std::map<int, std::vector<double>> values_by_point(const Records& records, std::size_t response);

/// The two-sided 95 % interval of a mean from n values: mean ± t(0.975, n-1) se. NaN half-width
/// for n < 2.
double half_width_95(const ReplicateSpread& spread);

/// The common run variance s0² the points' sample variances are moderated towards: the
/// exponential of the mean over points of log s² - ψ(d/2) + log(d/2) (d = n - 1; Smyth 2004,
/// below), which is robust to one point with wild replicates where the pooled mean of s² is not;
/// the pooled variance when every replicated point's runs agree exactly; NaN without replicates.
double prior_variance(const std::vector<ReplicateSpread>& spreads);

/// The variance of each point's mean, for the surrogates; nothing when no point has two values
/// (the noise is then unknown, and `auto` may estimate a nugget). A sample variance from a few
/// replicates is itself very uncertain (from 3 values it has 2 degrees of freedom: a factor of 3
/// either way is common), so each is moderated towards prior_variance, as in Smyth's
/// empirical-Bayes moderated variances (Stat. Appl. Genet. Mol. Biol. 3(1), 2004):
/// s~² = (d s² + d0 s0²) / (d + d0) with d = n - 1 and d0 = kPriorDegrees, then divided by n. A
/// point with one value gets s0² over 1. Heteroscedastic noise stays visible: a point whose
/// replicates scatter widely keeps most of its own variance.
std::optional<Eigen::VectorXd> noise_of_means(const std::vector<ReplicateSpread>& spreads);

/// The prior degrees of freedom of the moderation: the pooled variance weighs as much as a point
/// of five replicates.
inline constexpr double kPriorDegrees = 4.0;

}  // namespace dmls::campaign
