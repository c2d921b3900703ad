#include "campaign/store/point_means.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sf_psi.h>

#include <algorithm>
#include <cmath>

namespace dmls::campaign {

ReplicateSpread spread_of(const std::vector<double>& values) {
  ReplicateSpread s;
  double sum = 0.0;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    sum += v;
    ++s.n;
  }
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double squares = 0.0;
  for (const double v : values) {
    if (std::isfinite(v)) squares += (v - s.mean) * (v - s.mean);
  }
  s.sd = std::sqrt(squares / (s.n - 1));
  s.se = s.sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

std::map<int, std::vector<double>> values_by_point(const Records& records, std::size_t response) {
  std::map<int, std::vector<double>> values;
  for (const auto& [key, record] : records) {
    if (!record.ok || response >= record.responses.size()) continue;
    if (!std::isfinite(record.responses[response])) continue;
    values[key.point].push_back(record.responses[response]);
  }
  return values;
}

double half_width_95(const ReplicateSpread& spread) {
  if (spread.n < 2) return NAN;
  return gsl_cdf_tdist_Pinv(0.975, spread.n - 1.0) * spread.se;
}

double prior_variance(const std::vector<ReplicateSpread>& spreads) {
  // E[log s²] = log σ² + ψ(d/2) - log(d/2) for s² ~ σ² χ²_d / d, so each point gives an unbiased
  // estimate of log σ²; their mean is robust to one wild point, unlike the mean of s².
  double sum = 0.0;
  int count = 0;
  double squares = 0.0, degrees = 0.0;
  for (const ReplicateSpread& s : spreads) {
    if (s.n < 2) continue;
    const double d = s.n - 1.0;
    squares += d * s.sd * s.sd;
    degrees += d;
    if (!(s.sd > 0.0)) continue;
    sum += std::log(s.sd * s.sd) - gsl_sf_psi(d / 2) + std::log(d / 2);
    ++count;
  }
  if (degrees == 0.0) return NAN;
  // Points whose replicates agree exactly (a deterministic response) have no logarithm.
  return count == 0 ? squares / degrees : std::exp(sum / count);
}

std::optional<Eigen::VectorXd> noise_of_means(const std::vector<ReplicateSpread>& spreads) {
  const double prior = prior_variance(spreads);
  if (std::isnan(prior)) return std::nullopt;
  Eigen::VectorXd noise(static_cast<Eigen::Index>(spreads.size()));
  for (std::size_t i = 0; i < spreads.size(); ++i) {
    const ReplicateSpread& s = spreads[i];
    const double d = s.n - 1.0;
    const double moderated =
        s.n < 2 ? prior : (d * s.sd * s.sd + kPriorDegrees * prior) / (d + kPriorDegrees);
    noise(static_cast<Eigen::Index>(i)) = moderated / std::max(s.n, 1);
  }
  return noise;
}

}  // namespace dmls::campaign
