#pragma once
// The points two campaigns both ran, and each response there side by side: the means over the
// replicate beds, their spread, the difference and whether it stands out of the noise. Values stay
// in SI, as points.csv holds them.

#include <cstddef>
#include <string>
#include <vector>

#include "csv/csv_reader.hpp"

namespace dmls::reports {

/// Two factor values are the same setting when they agree to this relative difference: the
/// stores write 17 significant digits, so a setting read back from either is the same number,
/// but a design computed on another machine may differ in its last bits.
inline constexpr double kSameSettingTolerance = 1e-9;

/// A difference of two means is beyond the noise when it exceeds this many standard errors of
/// the difference, sqrt(se1² + se2²): about 95 % of differences of pure noise stay within it.
inline constexpr double kNoiseMultiple = 2.0;

/// A point of each store at the same setting of every factor: rows of their points.csv.
struct SharedPoint {
  std::size_t first_row = 0;
  std::size_t second_row = 0;
  int first_id = 0;
  int second_id = 0;
};

/// The rows of two points.csv tables (docs/campaigns.md) at the same setting of every factor in
/// `factors` (within kSameSettingTolerance), in the order of the first; each row of either is
/// used once. Rows with a factor that is not a number match nothing.
std::vector<SharedPoint> shared_points(const csv::CsvFile& first, const csv::CsvFile& second,
                                       const std::vector<std::string>& factors);

/// Whether a difference stands out of the noise of the two means.
enum class NoiseVerdict {
  within,   ///< |difference| <= kNoiseMultiple * its standard error
  beyond,   ///< larger
  unknown,  ///< a side has fewer than 2 replicates, so its standard error is not known
};

/// One response at one shared point: each side's mean, sd and standard error over its replicate
/// beds (NaN for fewer than 2), the difference second - first and the verdict on it.
struct ResponsePair {
  double first_mean = 0.0, first_sd = 0.0, first_se = 0.0;
  double second_mean = 0.0, second_sd = 0.0, second_se = 0.0;
  double difference = 0.0;
  NoiseVerdict verdict = NoiseVerdict::unknown;
};

/// `response` at `point`: points.csv's <response>_mean, _sd and _se columns of each store.
ResponsePair response_pair(const csv::CsvFile& first, const csv::CsvFile& second,
                           const SharedPoint& point, const std::string& response);

/// The verdict on a difference of two means with standard errors `first_se` and `second_se`.
NoiseVerdict noise_verdict(double difference, double first_se, double second_se);

}  // namespace dmls::reports
