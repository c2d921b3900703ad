#include "campaign/point_means.hpp"

#include <gsl/gsl_cdf.h>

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

std::optional<Eigen::VectorXd> noise_of_means(const std::vector<ReplicateSpread>& spreads) {
  double squares = 0.0;
  double degrees = 0.0;
  for (const ReplicateSpread& s : spreads) {
    if (s.n < 2) continue;
    squares += (s.n - 1) * s.sd * s.sd;
    degrees += s.n - 1;
  }
  if (degrees == 0.0) return std::nullopt;
  const double pooled = squares / degrees;
  Eigen::VectorXd noise(static_cast<Eigen::Index>(spreads.size()));
  for (std::size_t i = 0; i < spreads.size(); ++i) {
    const ReplicateSpread& s = spreads[i];
    const double d = s.n - 1.0;
    const double moderated =
        s.n < 2 ? pooled : (d * s.sd * s.sd + kPriorDegrees * pooled) / (d + kPriorDegrees);
    noise(static_cast<Eigen::Index>(i)) = moderated / std::max(s.n, 1);
  }
  return noise;
}

}  // namespace dmls::campaign
