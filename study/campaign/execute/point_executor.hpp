#pragma once
// Where a campaign's simulations run: the piece of the runner that can be swapped.
//
// The runner (campaign_runner.cpp) decides what to run — which beds are missing, which points
// are pending, what the analysis adds — and owns the records and the tables. An executor only
// runs what it is given and hands each finished point back on the runner's thread, so the runner
// stays the single writer of the store's records whether the simulations run on a thread pool
// (ThreadedExecutor) or on MPI ranks (MpiExecutor).

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "campaign/store/campaign_store.hpp"

namespace dmls::campaign {

/// One simulation to run: a point, or the bed that point (and all sharing its fingerprint) needs.
struct Job {
  int id = 0;  ///< the point's id (for a bed: the point whose input makes it)
  std::vector<std::pair<std::string, double>> factors;  ///< key and value of each factor
  std::string bed;                                      ///< the bed fingerprint
  int replicate = 1;  ///< which of the point's replicate beds (replicates.hpp)

  RecordKey key() const { return {id, replicate}; }
};

/// Called with points that finished (done or failed) since the last call, on the thread that
/// called run_points; the runner rewrites its tables once per call.
using PointsFinished = std::function<void(std::vector<PointRecord>)>;

/// Called about once a second while points run, on the thread that called run_points, with
/// what each running simulation is doing (its point and replicate -> its stage, e.g. "laser,
/// layer 1"), for the progress display.
using PointsRunning = std::function<void(const std::map<RecordKey, std::string>&)>;

/// The beds that could not be made: bed fingerprint -> why (the simulation's error message).
using BedFailures = std::map<std::string, std::string>;

/// Runs beds and points for the runner. A class running simulations somewhere derives from it.
class PointExecutor {
 public:
  virtual ~PointExecutor() = default;

  /// Makes every bed of `beds` and saves it in the store, and returns those whose simulation
  /// failed (an unstable pour, say): their points are then recorded as failed, not the campaign
  /// stopped. Throws when the store cannot be written (a full disk), which ends the run.
  virtual BedFailures make_beds(const CampaignStore& store, const std::vector<Job>& beds) = 0;

  /// Runs every point of `points` on its bed (already in the store) into its point directory and
  /// passes its record to `finished`; does not write the records itself. Tells `running` what
  /// the running points do.
  virtual void run_points(const CampaignStore& store, const std::vector<Job>& points,
                          const PointsFinished& finished, const PointsRunning& running) = 0;
};

}  // namespace dmls::campaign
