#include "process_run.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace dmls::engine {

namespace {

constexpr int kSamplesPerStage = 200;

const char* type_of(const StageSpec& stage) {
  return std::visit(
      [](const auto& s) -> const char* {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, DepositSpec>) {
          return "deposit";
        } else if constexpr (std::is_same_v<S, RecoatSpec>) {
          return "recoat";
        } else if constexpr (std::is_same_v<S, LaserSpec>) {
          return "laser";
        } else if constexpr (std::is_same_v<S, HoldSpec>) {
          return "hold";
        } else if constexpr (std::is_same_v<S, CoolSpec>) {
          return "cool";
        } else {
          static_assert(kNoBranchFor<S>, "a stage without its name");
        }
      },
      stage);
}

}  // namespace

ProcessRun::ProcessRun(ProcessSpec spec, ProcessObserver& observer)
    : ProcessRun(std::move(spec), observer, Particles{}, ProcessPosition{}, HeatLedger{}) {}

ProcessRun ProcessRun::resume(ProcessSpec spec, ProcessObserver& observer, Particles particles,
                              ProcessPosition position, HeatLedger ledger) {
  return ProcessRun(std::move(spec), observer, std::move(particles), position, ledger);
}

ProcessRun::ProcessRun(ProcessSpec spec, ProcessObserver& observer, Particles particles,
                       ProcessPosition position, HeatLedger ledger)
    : spec_(std::move(spec)),
      observer_(&observer),
      particles_(std::move(particles)),
      position_(position),
      ledger_(ledger),
      time_(position.time) {
  check_process_spec(spec_);
  if (position_.layer < 1 || position_.stage >= spec_.stages.size()) {
    throw std::invalid_argument("resume position is outside the process");
  }
}

std::string_view ProcessRun::next_stage_type() const {
  if (finished()) return {};
  return type_of(spec_.stages[position_.stage]);
}

void ProcessRun::run_all() {
  while (!finished()) run_stage();
}

void ProcessRun::run_stage() {
  if (finished()) throw std::logic_error("the process has finished");
  const StageSpec& stage = spec_.stages[position_.stage];
  StageReport report;
  report.type = type_of(stage);
  report.layer = position_.layer;
  report.stage = position_.stage;
  report.start_time = time_;
  const auto start = std::chrono::steady_clock::now();
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, DepositSpec>) {
          deposit(s, report);
        } else if constexpr (std::is_same_v<S, RecoatSpec>) {
          recoat(s, report);
        } else if constexpr (std::is_same_v<S, LaserSpec>) {
          laser(s, report);
        } else if constexpr (std::is_same_v<S, HoldSpec>) {
          hold(s, report);
        } else if constexpr (std::is_same_v<S, CoolSpec>) {
          cool(s, report);
        } else {
          static_assert(kNoBranchFor<S>, "a stage the run cannot run");
        }
      },
      stage);
  report.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  end_stage(report.type, report);
  if (++position_.stage == spec_.stages.size()) {
    position_.stage = 0;
    ++position_.layer;
  }
  position_.time = time_;
}

ProcessState ProcessRun::state(std::string_view type) const {
  return ProcessState{particles_,   time_,   position_, type,    ledger_,
                      beam_missed_, beam_x_, beam_y_,   beam_on_};
}

double ProcessRun::sample_interval_for(double expected_duration) const {
  return std::isfinite(spec_.sample_interval) ? spec_.sample_interval
                                              : expected_duration / kSamplesPerStage;
}

void ProcessRun::begin_sampling(std::string_view type, double expected_duration) {
  sample_interval_ = sample_interval_for(expected_duration);
  next_sample_ = time_;
  next_snapshot_ = std::isfinite(spec_.snapshot_interval) ? time_ + spec_.snapshot_interval
                                                          : std::numeric_limits<double>::infinity();
  observe(type);
}

void ProcessRun::observe(std::string_view type) {
  if (time_ >= next_sample_) {
    observer_->sample(state(type));
    // Advance by whole intervals so that a long step does not shift later samples.
    next_sample_ += sample_interval_ *
                    std::max(1.0, std::floor((time_ - next_sample_) / sample_interval_) + 1.0);
  }
  if (time_ >= next_snapshot_) {
    observer_->snapshot(state(type));
    next_snapshot_ +=
        spec_.snapshot_interval *
        std::max(1.0, std::floor((time_ - next_snapshot_) / spec_.snapshot_interval) + 1.0);
  }
}

void ProcessRun::end_stage(std::string_view type, StageReport& report) {
  report.end_time = time_;
  report.particles = particles_.size();
  const ProcessState now = state(type);
  observer_->sample(now);
  observer_->snapshot(now);
  observer_->stage_finished(now, report);
  reports_.push_back(report);
}

double ProcessRun::layer_top() const {
  return position_.layer * spec_.bed.layer_thickness;
}

double ProcessRun::max_diameter() const {
  double largest = 0.0;
  for (const double r : particles_.radius) largest = std::max(largest, 2.0 * r);
  const double drawn = spec_.powder.sizes.value().max_diameter();
  return std::isfinite(drawn) ? std::max(largest, drawn) : std::max(largest, 1e-9);
}

}  // namespace dmls::engine
