// The progress lines of the deposit and recoat stages: what they say, and how often.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "simulation/mechanics_progress.hpp"

namespace dmls::simulation {
namespace {

TEST(MechanicsProgress, SaysWhereTheStageIsAndBoundsTheTimeLeft) {
  // 5 ms of at most 50 ms simulated in 10 s: at this rate the limit is 90 s away.
  EXPECT_EQ(mechanics_progress_line(1, "deposit", 5e-3, 50e-3, 0.31, 1e-3, 10.0),
            "layer 1 deposit: 5 of at most 50 ms simulated, RMS speed 310 mm/s (at rest below "
            "1 mm/s), 10 s so far, at most 90 s to go");
  EXPECT_NE(mechanics_progress_line(2, "recoat", 1e-3, 20e-3, 0.01, 2e-3, 300.0)
                .find("5 min so far, at most 95 min to go"),
            std::string::npos);
  EXPECT_NE(mechanics_progress_line(1, "deposit", 0.0, 50e-3, 0.0, 1e-3, 0.0)
                .find("time left unknown yet"),
            std::string::npos);
}

TEST(MechanicsProgress, FollowsTheMechanicalStagesOnlyAndRestartsAtEachStage) {
  engine::ProcessSpec spec;
  spec.stages = {engine::DepositSpec{.settle_speed = 1e-3, .max_duration = 0.05},
                 engine::RecoatSpec{.blade_speed = 0.1, .settle_speed = 2e-4, .max_settle = 0.05},
                 engine::LaserSpec{}};
  std::vector<std::string> lines;
  MechanicsProgress progress(
      spec, [&](const std::string& l) { lines.push_back(l); }, std::chrono::seconds(0));
  engine::Particles particles;
  engine::ParticleState p;
  p.radius = 1e-5;
  p.density = 7800.0;
  p.velocity = {0.0, 0.0, -0.5};
  particles.add(p);
  const auto at = [&](std::size_t stage, double time, std::string_view type) {
    progress.sample(engine::ProcessState{particles, time, {1, stage, time}, type, {}});
  };
  at(0, 0.0, "deposit");  // the stage's first sample starts its clocks
  EXPECT_TRUE(lines.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  at(0, 1e-3, "deposit");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("layer 1 deposit: 1 of at most 50 ms simulated, RMS speed 500 mm/s", 0),
            0u)
      << lines[0];
  at(1, 2e-3, "recoat");  // a new stage: its clocks start again
  EXPECT_EQ(lines.size(), 1u);
  at(1, 3e-3, "recoat");
  ASSERT_EQ(lines.size(), 2u);
  // The recoat's limit: the sweep over the bed at the blade's speed, then its settling.
  const auto& recoat = std::get<engine::RecoatSpec>(spec.stages[1]);
  const double limit = spec.bed.length / recoat.blade_speed + recoat.max_settle;
  EXPECT_NE(lines[1].find(fmt::format("1 of at most {:.3g} ms", 1e3 * limit)), std::string::npos)
      << lines[1];
  at(2, 4e-3, "laser");
  at(2, 5e-3, "laser");
  EXPECT_EQ(lines.size(), 2u) << "the thermal stages have progress of their own";
}

TEST(MechanicsProgress, WritesAtMostOneLinePerInterval) {
  engine::ProcessSpec spec;
  spec.stages = {engine::DepositSpec{.settle_speed = 1e-3, .max_duration = 0.05}};
  int lines = 0;
  MechanicsProgress progress(
      spec, [&](const std::string&) { ++lines; }, std::chrono::hours(1));
  engine::Particles particles;
  for (int k = 0; k < 100; ++k) {
    progress.sample(engine::ProcessState{particles, 1e-4 * k, {1, 0, 0.0}, "deposit", {}});
  }
  EXPECT_EQ(lines, 0);
}

}  // namespace
}  // namespace dmls::simulation
