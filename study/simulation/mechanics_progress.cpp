#include "simulation/mechanics_progress.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <variant>

namespace dmls::simulation {

namespace {

/// The settle speed and the simulated time limit of a mechanical stage, or nothing for another.
struct StageLimits {
  double settle_speed = 0.0;
  double limit = 0.0;
};

std::optional<StageLimits> limits_of(const engine::ProcessSpec& spec, std::size_t stage) {
  if (stage >= spec.stages.size()) return std::nullopt;
  if (const auto* d = std::get_if<engine::DepositSpec>(&spec.stages[stage])) {
    return StageLimits{d->settle_speed, d->max_duration};
  }
  if (const auto* r = std::get_if<engine::RecoatSpec>(&spec.stages[stage])) {
    return StageLimits{r->settle_speed, spec.bed.length / r->blade_speed + r->max_settle};
  }
  return std::nullopt;
}

double rms_speed(const engine::Particles& particles) {
  if (particles.size() == 0) return 0.0;
  double sum = 0.0;
  for (const engine::Vec3& v : particles.velocity) sum += v.x * v.x + v.y * v.y + v.z * v.z;
  return std::sqrt(sum / static_cast<double>(particles.size()));
}

std::string wall_time(double seconds) {
  if (seconds < 120.0) return fmt::format("{:.0f} s", seconds);
  return fmt::format("{:.0f} min", seconds / 60.0);
}

}  // namespace

std::string mechanics_progress_line(int layer, std::string_view stage, double simulated,
                                    double limit, double rms_speed, double settle_speed,
                                    double wall_seconds) {
  const double left =
      simulated > 0.0 ? wall_seconds / simulated * std::max(0.0, limit - simulated) : NAN;
  return fmt::format(
      "layer {} {}: {:.3g} of at most {:.3g} ms simulated, RMS speed {:.3g} mm/s (at rest below "
      "{:.3g} mm/s), {} so far, {}",
      layer, stage, 1e3 * simulated, 1e3 * limit, 1e3 * rms_speed, 1e3 * settle_speed,
      wall_time(wall_seconds),
      std::isfinite(left) ? "at most " + wall_time(left) + " to go" : "time left unknown yet");
}

MechanicsProgress::MechanicsProgress(const engine::ProcessSpec& spec,
                                     std::function<void(const std::string&)> line,
                                     Clock::duration every)
    : spec_(spec), line_(std::move(line)), every_(every) {}

void MechanicsProgress::sample(const engine::ProcessState& state) {
  const std::optional<StageLimits> limits = limits_of(spec_, state.position.stage);
  if (!limits) return;
  const Clock::time_point now = Clock::now();
  if (state.position.layer != stage_.layer || state.position.stage != stage_.stage) {
    stage_ = state.position;  // the stage's first sample: the clocks start
    stage_start_ = state.time;
    wall_start_ = last_line_ = now;
    return;
  }
  if (now - last_line_ < every_) return;
  last_line_ = now;
  line_(mechanics_progress_line(state.position.layer, state.stage_type, state.time - stage_start_,
                                limits->limit, rms_speed(state.particles), limits->settle_speed,
                                std::chrono::duration<double>(now - wall_start_).count()));
}

}  // namespace dmls::simulation
