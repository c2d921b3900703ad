#pragma once
// Folds the partial stores of a sliced campaign (`--points`, one per batch-scheduler task) into
// the campaign's store: `dmls-study merge DIR`.
//
// A partial store is a campaign store holding some of the points. Merging copies each finished
// point and each bed the campaign's store lacks (through a temporary name and a rename, so an
// interrupted merge leaves whole records), then rebuilds the tables and campaign.h5. Points the
// store already has are kept, so merging again changes nothing. A partial store of another
// campaign — another name, inputs fingerprint, factors or method, or other values for a point —
// is refused before anything is copied.

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace dmls::campaign {

/// Thrown when a partial store cannot be merged into the campaign; nothing was copied.
class ForeignStore : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MergeOutcome {
  int partials = 0;
  int copied = 0;   ///< points copied into the campaign's store
  int present = 0;  ///< points the store already had
  int beds = 0;     ///< beds copied
};

/// The partial stores under DIR/partials/, in name order.
std::vector<std::filesystem::path> partial_stores(const std::filesystem::path& campaign);

/// Merges `partials` into the store in `campaign` (created from the first partial when it holds
/// no campaign yet). Throws ForeignStore, or config::InputError when its campaign.toml no longer
/// loads.
MergeOutcome merge_partials(const std::filesystem::path& campaign,
                            const std::vector<std::filesystem::path>& partials);

}  // namespace dmls::campaign
