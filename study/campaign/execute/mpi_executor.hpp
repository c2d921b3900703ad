#pragma once
// Runs a campaign's simulations on MPI ranks: the executor of rank 0 under
// `mpirun -np N dmls-study campaign.toml`.
//
// Rank 0 only schedules and writes: it hands one job at a time to each idle worker rank (a bed,
// then — once the beds are stored — the points), so fast and slow jobs balance themselves. A
// worker runs each job in a child process of its own (isolated_job.hpp) and sends back the
// result with every file the job wrote; rank 0 writes them into the store, so it is the store's
// only writer. Workers read the beds from the store (a filesystem shared by the ranks, as the
// campaign file and the executable are): a bed is written once and read by every point, and
// shipping it to each rank again and again would cost more than reading it.
//
// A job whose process died (killed, crashed) is re-queued once, then a point is recorded as failed
// and a bed fails the run. A point the simulation itself rejects fails at once, as in a threaded
// run: the simulation is deterministic, so a second attempt would fail the same way.
//
// A worker rank that falls silent — no heartbeat for the silence limit while it runs a job —
// is given up: its job is re-queued as if its process had died, and it gets no more work. Under
// `mpirun --enable-recovery` the other ranks live on and the campaign finishes; plain mpirun
// ends the whole job when a rank dies (docs/scaling.md).

#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "campaign/execute/point_executor.hpp"

namespace dmls::campaign {

class MpiExecutor : public PointExecutor {
 public:
  /// Schedules onto ranks 1 .. ranks - 1 of MPI_COMM_WORLD; gives up a rank silent for
  /// `silence_limit` while it runs a job.
  MpiExecutor(int ranks, std::chrono::seconds silence_limit);
  /// Waits for the jobs still running, then tells every worker still heard to stop.
  ~MpiExecutor() override;
  MpiExecutor(const MpiExecutor&) = delete;
  MpiExecutor& operator=(const MpiExecutor&) = delete;

  BedFailures make_beds(const CampaignStore& store, const std::vector<Job>& beds) override;
  void run_points(const CampaignStore& store, const std::vector<Job>& points,
                  const PointsFinished& finished, const PointsRunning& running) override;

  /// The worker ranks given up so far.
  const std::set<int>& lost_ranks() const { return lost_ranks_; }

 private:
  struct Attempt {
    Job job;
    int tries = 0;
  };
  /// Called with a job and what its process sent back: result (or {"error": ...}) and files.
  using ResultHandler =
      std::function<void(const Job&, const nlohmann::json& result, const nlohmann::json& files)>;

  /// Runs every job of one kind ("bed", "point") on the workers, re-queueing lost jobs once;
  /// tells `running` (when set) what the running jobs do, as their heartbeats say.
  void schedule(const std::string& kind, const std::vector<Job>& jobs, const ResultHandler& handle,
                const PointsRunning& running = {});
  /// Passes the running jobs' latest activities to `running`, at most once a second.
  void tell_running(const PointsRunning& running);
  /// Hands queued jobs to the idle workers.
  void dispatch(const std::string& kind, std::deque<Attempt>& queue);
  /// A job that did not finish: re-queued on its first loss, then failed.
  void lost(const std::string& kind, const Attempt& attempt, int rank, const std::string& reason,
            std::deque<Attempt>& queue, const ResultHandler& handle);
  /// Takes the jobs of the ranks not heard from for the silence limit off them, and gives the
  /// ranks up.
  std::map<int, Attempt> drop_silent_ranks();
  /// Gives up the ranks running a job that were not heard from for the silence limit.
  void give_up_silent_ranks(const std::string& kind, std::deque<Attempt>& queue,
                            const ResultHandler& handle);

  int ranks_ = 1;
  std::chrono::seconds silence_limit_;
  std::map<int, Attempt> running_;                                   ///< by rank
  std::map<int, std::chrono::steady_clock::time_point> last_heard_;  ///< ranks running a job
  std::set<int> lost_ranks_;
  std::map<int, std::string> activity_;  ///< by rank, from the heartbeats
  std::chrono::steady_clock::time_point told_running_;
};

}  // namespace dmls::campaign
