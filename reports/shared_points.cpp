#include "shared_points.hpp"

#include <algorithm>
#include <cmath>

namespace dmls::reports {

namespace {

bool same_setting(double a, double b) {
  return std::isfinite(a) && std::isfinite(b) &&
         std::abs(a - b) <= kSameSettingTolerance * std::max(std::abs(a), std::abs(b));
}

}  // namespace

std::vector<SharedPoint> shared_points(const csv::CsvFile& first, const csv::CsvFile& second,
                                       const std::vector<std::string>& factors) {
  std::vector<SharedPoint> shared;
  std::vector<bool> taken(second.rows(), false);
  for (std::size_t a = 0; a < first.rows(); ++a) {
    for (std::size_t b = 0; b < second.rows(); ++b) {
      if (taken[b]) continue;
      const bool same = std::all_of(factors.begin(), factors.end(), [&](const std::string& f) {
        return same_setting(first.number(a, f), second.number(b, f));
      });
      if (!same) continue;
      taken[b] = true;
      shared.push_back({a, b, static_cast<int>(first.number(a, "id")),
                        static_cast<int>(second.number(b, "id"))});
      break;
    }
  }
  return shared;
}

NoiseVerdict noise_verdict(double difference, double first_se, double second_se) {
  if (!std::isfinite(first_se) || !std::isfinite(second_se)) return NoiseVerdict::unknown;
  const double noise = std::sqrt(first_se * first_se + second_se * second_se);
  return std::abs(difference) > kNoiseMultiple * noise ? NoiseVerdict::beyond
                                                       : NoiseVerdict::within;
}

ResponsePair response_pair(const csv::CsvFile& first, const csv::CsvFile& second,
                           const SharedPoint& point, const std::string& response) {
  ResponsePair pair;
  pair.first_mean = first.number(point.first_row, response + "_mean");
  pair.first_sd = first.number(point.first_row, response + "_sd");
  pair.first_se = first.number(point.first_row, response + "_se");
  pair.second_mean = second.number(point.second_row, response + "_mean");
  pair.second_sd = second.number(point.second_row, response + "_sd");
  pair.second_se = second.number(point.second_row, response + "_se");
  pair.difference = pair.second_mean - pair.first_mean;
  pair.verdict = std::isfinite(pair.difference)
                     ? noise_verdict(pair.difference, pair.first_se, pair.second_se)
                     : NoiseVerdict::unknown;
  return pair;
}

}  // namespace dmls::reports
