#pragma once
// Progress of the mechanical stages, whose length is not known in advance.
//
// A deposit or a recoat ends when the bed is at rest (its RMS speed below the stage's settle
// speed) or at the stage's time limit, and the bed of a campaign spends most of its minutes
// there. So every few seconds of wall time a line says where the stage is: the simulated time
// against its limit, the RMS speed against the stop criterion, the wall time so far and an upper
// bound of the time left (the stage's rate so far, run to the limit).

#include <chrono>
#include <functional>
#include <string>

#include "engine/process/process_run.hpp"

namespace dmls::simulation {

class MechanicsProgress {
 public:
  using Clock = std::chrono::steady_clock;

  /// Lines go to `line`, one per `every` of wall time at most, during the deposit and recoat
  /// stages of `spec` (which must outlive this).
  MechanicsProgress(const engine::ProcessSpec& spec, std::function<void(const std::string&)> line,
                    Clock::duration every = std::chrono::seconds(5));

  /// Called at every sample of the process (ProcessObserver::sample).
  void sample(const engine::ProcessState& state);

 private:
  const engine::ProcessSpec& spec_;
  std::function<void(const std::string&)> line_;
  Clock::duration every_;
  engine::ProcessPosition stage_{0, 0, 0.0};  ///< the stage being followed (layer, index)
  double stage_start_ = 0.0;                  ///< its simulated start
  Clock::time_point wall_start_, last_line_;
};

/// One progress line of a mechanical stage (the text MechanicsProgress writes), from the
/// simulated time since the stage began and its limit, the bed's RMS speed and the settle speed
/// that ends the stage, and the wall seconds so far.
std::string mechanics_progress_line(int layer, std::string_view stage, double simulated,
                                    double limit, double rms_speed, double settle_speed,
                                    double wall_seconds);

}  // namespace dmls::simulation
