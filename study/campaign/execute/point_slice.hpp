#pragma once
// A slice of a campaign's design points for one batch-scheduler task: `--points 1-12,20`.
//
// Ids are those of the store and results.csv (1-based). A slice runs into its own partial store,
// DIR/partials/<slice>/, which `dmls-study merge DIR` folds into the campaign (store_merge.hpp).

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dmls::campaign {

/// Thrown for a --points value that is not a list of id ranges or names points the design lacks.
class BadPointSlice : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct PointSlice {
  std::string text;                         ///< as given: "1-12,20"
  std::vector<std::pair<int, int>> ranges;  ///< first, last (inclusive), in the given order

  /// The name of the slice's partial store: the text with ',' as '_' ("1-12_20").
  std::string directory_name() const;
  /// The ids of the slice, ascending and once each; throws BadPointSlice when one exceeds
  /// `design_points`.
  std::vector<int> ids_within(long design_points) const;
};

/// Parses "A-B" ranges and single ids separated by commas; throws BadPointSlice saying what is
/// wrong.
PointSlice parse_point_slice(const std::string& text);

}  // namespace dmls::campaign
