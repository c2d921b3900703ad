#pragma once
// A DMLS process simulation: the stages of a ProcessSpec run one after another on one bed.
//
// ProcessRun owns the particles and walks through the layers and their stages: deposit and
// recoat run the DEM mechanics; laser and hold freeze the settled bed and integrate heat alone on
// its contact network. It reports what happens to a ProcessObserver (time series samples,
// snapshots, scan paths, stage summaries), so the engine writes no files itself. A run can stop
// after any stage and a new one continue from the saved bed (`resume`), which is how a campaign
// makes one bed and re-uses it for every laser setting.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/dem_system.hpp"
#include "engine/laser/scan_path.hpp"
#include "engine/particles.hpp"
#include "engine/process/bed_walls.hpp"
#include "engine/process/process_spec.hpp"
#include "engine/thermal/heat_ledger.hpp"

namespace dmls::engine {

/// Where a run is: layer (1-based) and stage of the layer's cycle (0-based), and the process
/// time when that stage begins.
struct ProcessPosition {
  int layer = 1;
  std::size_t stage = 0;
  double time = 0.0;
};

/// What one finished stage did.
struct StageReport {
  std::string type;  ///< deposit, recoat, laser, hold, cool
  int layer = 1;
  std::size_t stage = 0;
  double start_time = 0.0;
  double end_time = 0.0;
  std::int64_t steps = 0;
  double time_step = 0.0;  ///< the step used (the last, for a deposit or recoat)
  std::size_t particles = 0;
  std::size_t removed = 0;    ///< particles that left the bed during the stage
  std::size_t contacts = 0;   ///< particle-particle contacts (thermal stages: of the network)
  double wall_seconds = 0.0;  ///< elapsed real time
  std::string note;           ///< why a settling stage ended, which step a thermal stage used
};

/// The state an observer sees.
struct ProcessState {
  const Particles& particles;
  double time;
  ProcessPosition position;
  std::string_view stage_type;
  HeatLedger ledger;         ///< since the start of the process
  double beam_missed = 0.0;  ///< J of beam energy that fell between particles or off the bed
  double beam_x = 0.0, beam_y = 0.0;
  bool beam_on = false;
};

class ProcessObserver {
 public:
  virtual ~ProcessObserver() = default;
  virtual void sample(const ProcessState&) {}
  virtual void snapshot(const ProcessState&) {}
  virtual void scan_path(int /*layer*/, const ScanPath&) {}
  virtual void stage_finished(const ProcessState&, const StageReport&) {}
  /// Warnings and notes for the log.
  virtual void note(std::string_view) {}
};

class ProcessRun {
 public:
  /// A run from an empty build plate. Throws std::invalid_argument for an invalid spec.
  ProcessRun(ProcessSpec spec, ProcessObserver& observer);
  /// A run that continues at `position` with the particles of an earlier run.
  static ProcessRun resume(ProcessSpec spec, ProcessObserver& observer, Particles particles,
                           ProcessPosition position, HeatLedger ledger = {});

  bool finished() const { return position_.layer > spec_.layers; }
  /// The type of the next stage ("deposit", ...); empty when finished.
  std::string_view next_stage_type() const;
  void run_stage();
  void run_all();

  const Particles& particles() const { return particles_; }
  const ProcessPosition& position() const { return position_; }
  const HeatLedger& ledger() const { return ledger_; }
  double beam_missed() const { return beam_missed_; }
  const std::vector<StageReport>& reports() const { return reports_; }
  const ProcessSpec& spec() const { return spec_; }

 private:
  ProcessRun(ProcessSpec spec, ProcessObserver& observer, Particles particles,
             ProcessPosition position, HeatLedger ledger);

  void deposit(const DepositSpec& s, StageReport& report);
  void recoat(const RecoatSpec& s, StageReport& report);
  void laser(const LaserSpec& s, StageReport& report);
  void hold(const HoldSpec& s, StageReport& report);
  void cool(const CoolSpec& s, StageReport& report);
  /// Conduction only for `duration` (hold), or until a cool stage's measure has fallen to its end
  /// temperature (`until`, at most `duration`).
  void conduct(double duration, const CoolSpec* until, StageReport& report);

  DemSettings mechanics_settings(FarWall far) const;
  /// Runs `system` until the RMS speed is below settle_speed (after min_time) or max_time.
  void settle(DemSystem& system, double settle_speed, double min_time, double max_time,
              StageReport& report);
  /// Steps `system` for `duration`, sampling and snapshotting on the way.
  void advance_mechanics(DemSystem& system, double duration, StageReport& report);
  void finish_mechanics(DemSystem& system, StageReport& report);
  /// The particles and the heat ledger (this stage's conduction added) of `system`.
  void take_mechanics_state(const DemSystem& system);
  std::string conduction_note(const DemSystem& system) const;
  double layer_top() const;
  double max_diameter() const;

  ProcessState state(std::string_view type) const;
  /// The time between samples of a stage expected to last at most `expected_duration`: the
  /// spec's, or (NaN in the spec) a 200th of that duration.
  double sample_interval_for(double expected_duration) const;
  /// Starts a stage's sampling: a sample now, then every sample_interval_for(expected_duration).
  void begin_sampling(std::string_view type, double expected_duration);
  /// Samples and snapshots that are due at the current time.
  void observe(std::string_view type);
  bool observation_due() const { return time_ >= next_sample_ || time_ >= next_snapshot_; }
  void end_stage(std::string_view type, StageReport& report);

  ProcessSpec spec_;
  ProcessObserver* observer_;
  Particles particles_;
  ProcessPosition position_;
  HeatLedger ledger_;
  HeatLedger mechanics_opening_;  ///< the ledger when the running mechanical stage began
  /// The thread-count governor of the last mechanical stage, handed to the next (unset before the
  /// first: its system starts one).
  std::optional<ThreadGovernor> governor_;
  /// The laser and hold stages' own (a thermal step's rate is not a mechanical one's); it takes
  /// the team at its first stage.
  ThreadGovernor thermal_governor_{1};
  double beam_missed_ = 0.0;
  double time_ = 0.0;
  double next_sample_ = 0.0;
  double next_snapshot_ = 0.0;
  double sample_interval_ = 0.0;
  double beam_x_ = 0.0, beam_y_ = 0.0;
  bool beam_on_ = false;
  std::vector<StageReport> reports_;
};

}  // namespace dmls::engine
