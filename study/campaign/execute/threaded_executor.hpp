#pragma once
// Runs a campaign's simulations in this process: the executor of a run without mpirun.
//
// Beds (the mechanics of deposit and recoat, the expensive part; several when the campaign has
// replicates) and then the points (thermal stages on a copy of their bed, seconds each) run
// concurrently, as many at a time as there are threads and jobs, each with its share of the
// threads for its own loops, so the cores are never oversubscribed: one bed gets every thread,
// two beds on two threads one each. Beds made or loaded once stay in memory for the points.

#include <map>
#include <string>

#include "campaign/execute/point_executor.hpp"

namespace dmls::campaign {

class ThreadedExecutor : public PointExecutor {
 public:
  ThreadedExecutor(const config::Config& campaign, int threads);

  BedFailures make_beds(const CampaignStore& store, const std::vector<Job>& beds) override;
  void run_points(const CampaignStore& store, const std::vector<Job>& points,
                  const PointsFinished& finished, const PointsRunning& running) override;

 private:
  /// Loads the stored beds of `points` that are not in memory yet.
  void load_beds(const CampaignStore& store, const std::vector<Job>& points);

  const config::Config& campaign_;
  int threads_ = 1;
  std::map<std::string, simulation::BedStart> beds_;
};

}  // namespace dmls::campaign
