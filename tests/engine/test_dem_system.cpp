// DemSystem as a whole: determinism across thread counts, blow-up detection, departures, the
// time-step check, and history carried across neighbour-list rebuilds.

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include "engine/dem_system.hpp"
#include "engine/insertion/insertion.hpp"
#include "engine/time_step_check.hpp"
#include "support/engine_inputs.hpp"

namespace dmls::engine {
namespace {

constexpr double kForever = std::numeric_limits<double>::infinity();

Material soft_steel() {
  Material m = dmls::testing::steel();
  m.mechanics_youngs_modulus = 5e6;
  return m;
}

DemSettings settling_settings() {
  DemSettings settings;
  settings.time_step = 5e-7;
  settings.skin = 15e-6;
  return settings;
}

/// A jittered lattice of 30 um spheres above a floor, inside a box: falls and settles.
DemSystem falling_bed(DemSettings settings = settling_settings()) {
  Particles p;
  const LatticeRequest lattice{{{0, 0, 0}, {1.24e-3, 0.62e-3, 0.31e-3}},
                               31e-6,
                               0.5e-6,
                               {SizeDistribution::mono(30e-6), 7800.0, 0, {1e-3, 0, -0.05}, 300.0},
                               9};
  insert_lattice(p, lattice);
  std::vector<Wall> walls{
      {BoxWall({0, 0, 0}, {1.24e-3, 0.62e-3, 1e-3}, Containment::container), {}, kForever, 0}};
  return DemSystem(std::move(p), {soft_steel()}, std::move(walls), settings);
}

/// Every run's final positions equal the first run's, bit for bit.
void expect_identical(const std::vector<std::vector<Vec3>>& positions) {
  for (std::size_t k = 1; k < positions.size(); ++k) {
    ASSERT_EQ(positions[k].size(), positions[0].size());
    for (std::size_t i = 0; i < positions[0].size(); ++i) {
      ASSERT_TRUE(positions[k][i] == positions[0][i]) << "particle " << i << ", run " << k;
    }
  }
}

TEST(DemSystem, TrajectoriesAreBitIdenticalForAnyThreadCount) {
  const int before = omp_get_max_threads();
  std::vector<std::vector<Vec3>> positions;
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    DemSystem system = falling_bed();
    ASSERT_GT(system.particles().size(), 4000u) << "too small to run in parallel";
    system.run(600);
    EXPECT_GT(system.contacts(), 1000u);
    positions.push_back(system.particles().position);
  }
  omp_set_num_threads(before);
  expect_identical(positions);
}

TEST(DemSystem, TheThreadGovernorChangesTheTimeNotTheTrajectory) {
  // A governed run advances in timed chunks on the governor's thread count; the same run in one
  // piece on the full team gives the same positions, bit for bit.
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  std::vector<std::vector<Vec3>> positions;
  for (const bool adapt : {false, true}) {
    DemSettings settings = settling_settings();
    settings.adapt_threads = adapt;
    DemSystem system = falling_bed(settings);
    system.run(600);  // the governor's choice depends on the machine's load: not tested here
    positions.push_back(system.particles().position);
  }
  omp_set_num_threads(before);
  expect_identical(positions);
}

TEST(DemSystem, SwitchingBetweenOneThreadAndATeamMidRunKeepsTheTrajectory) {
  // One thread runs the force pass in one sweep with the pair slots in the owner ring, a team in
  // two passes with the slots in the partner order; each switch makes fresh zeroed slots in the
  // other order. Contacts open and close while the bed settles, so a slot holding what the
  // other order left, where the gather expects a zero, would show.
  const int before = omp_get_max_threads();
  std::vector<std::vector<Vec3>> positions;
  for (const bool switching : {false, true}) {
    DemSettings settings = settling_settings();
    settings.adapt_threads = false;
    omp_set_num_threads(1);
    DemSystem system = falling_bed(settings);
    for (const int threads : {2, 1, 2, 1}) {
      omp_set_num_threads(switching ? threads : 1);
      system.run(150);
    }
    EXPECT_GT(system.contacts(), 1000u);
    positions.push_back(system.particles().position);
  }
  omp_set_num_threads(before);
  expect_identical(positions);
}

TEST(DemSystem, ThePairRingChangesTheCostNotTheTrajectory) {
  // One thread keeps its pair slots in a ring (pair_slots.hpp); a ring of 64 slots (raised to a
  // batch's run, a few thousand) wraps many times per force pass and leaves the pairs whose
  // partners lie far ahead in slots of their own. The trajectories match, bit for bit, those of
  // the default ring (which holds this bed's whole list) and of a team, which keeps a slot per
  // pair.
  const int before = omp_get_max_threads();
  std::vector<std::vector<Vec3>> positions;
  for (const auto& [threads, ring] : {std::pair{1, 8192}, std::pair{1, 64}, std::pair{2, 64}}) {
    omp_set_num_threads(threads);
    DemSettings settings = settling_settings();
    settings.adapt_threads = false;
    settings.pair_ring_slots = static_cast<std::size_t>(ring);
    DemSystem system = falling_bed(settings);
    system.run(600);
    EXPECT_GT(system.contacts(), 1000u);
    positions.push_back(system.particles().position);
  }
  omp_set_num_threads(before);
  expect_identical(positions);
}

TEST(DemSystem, ARingThatIsNotAPowerOfTwoIsRefused) {
  DemSettings settings = settling_settings();
  settings.pair_ring_slots = 1000;
  EXPECT_THROW(falling_bed(settings), std::invalid_argument);
}

TEST(DemSystem, TheNearSkinChangesTheCostNotTheTrajectory) {
  // The near list only drops pairs that do not touch, and carries the history of the others, so
  // trajectories are bit-identical whatever its skin; a small one is re-selected often.
  std::vector<std::vector<Vec3>> positions;
  for (const double fraction : {1.0, 0.2, 0.05}) {
    DemSettings settings = settling_settings();
    settings.near_skin_fraction = fraction;
    DemSystem system = falling_bed(settings);
    system.run(600);
    EXPECT_GT(system.contacts(), 1000u);
    if (fraction < 1.0) {
      EXPECT_GT(system.neighbors().selections(), system.neighbors().builds());
      EXPECT_LT(system.neighbors().pairs(), system.neighbors().candidate_pairs());
    }
    positions.push_back(system.particles().position);
  }
  expect_identical(positions);
}

TEST(DemSystem, TheSkinChangesTheCostAndTheTrajectoryOnlyAtRounding) {
  // A wider skin rebuilds the lists less often. The pairs that touch are the same; what differs
  // is the order the particles are in after each build (they are reordered every 20 builds),
  // and with it the order their forces are summed in: rounding, not physics.
  std::vector<std::map<std::int64_t, Vec3>> by_id;
  std::vector<std::size_t> builds;
  for (const double skin : {7.5e-6, 30e-6}) {
    DemSettings settings = settling_settings();
    settings.skin = skin;
    DemSystem system = falling_bed(settings);
    system.run(600);
    EXPECT_GT(system.contacts(), 1000u);
    builds.push_back(system.neighbors().builds());
    std::map<std::int64_t, Vec3>& positions = by_id.emplace_back();
    const Particles& p = system.particles();
    for (std::size_t i = 0; i < p.size(); ++i) positions[p.id[i]] = p.position[i];
  }
  EXPECT_LT(builds[1], builds[0]);
  ASSERT_EQ(by_id[0].size(), by_id[1].size());
  double largest = 0.0;
  for (const auto& [id, at] : by_id[0]) largest = std::max(largest, norm(at - by_id[1].at(id)));
  EXPECT_LT(largest, 1e-15) << "m, of 30 um spheres (3.6e-18 m on this machine)";
}

TEST(DemSystem, ANearSkinFractionOutsideZeroToOneIsRefused) {
  for (const double fraction : {0.0, -0.1, 1.5}) {
    DemSettings settings;
    settings.near_skin_fraction = fraction;
    EXPECT_THROW(falling_bed(settings), std::invalid_argument) << fraction;
  }
}

TEST(DemSystem, ContactHistorySurvivesRebuildsAndReordering) {
  // A sphere resting on an incline below the sliding angle must stay put while lists are rebuilt
  // (a lost tangential spring would let it creep). Reordering happens at every build here.
  Particles p;
  p.add({{0, 0, 15e-6}, {}, {}, 15e-6, 7800.0, 0, 300.0});
  p.add({{1e-3, 0, 15e-6}, {0.05, 0, 0}, {}, 15e-6, 7800.0, 0, 300.0});  // moves: forces rebuilds
  Material m = soft_steel();
  m.friction = 0.5;
  m.rolling_friction = 0.2;  // stops rolling too
  DemSettings settings;
  settings.time_step = 5e-7;
  settings.skin = 2e-6;
  settings.rebuilds_between_sorts = 1;
  settings.gravity = {9.81 * 0.2, 0, -9.81};  // an 11 degree slope
  std::vector<Wall> floor{{PlaneWall({0, 0, 0}, {0, 0, 1}), {}, kForever, 0}};
  DemSystem system(std::move(p), {m}, std::move(floor), settings);
  system.run(20000);
  EXPECT_GT(system.neighbors().builds(), 20u);
  const auto& q = system.particles();
  const std::size_t resting = q.id[0] == 1 ? 0 : 1;
  EXPECT_LT(std::abs(q.position[resting].x), 1e-7) << "the resting sphere crept down the slope";
}

TEST(DemSystem, BlowUpStopsWithTheStepAndTheLikelyCause) {
  Particles p;
  p.add({{0, 0, 0}, {}, {}, 15e-6, 7800.0, 0, 300.0});
  p.add({{25e-6, 0, 0}, {}, {}, 15e-6, 7800.0, 0, 300.0});  // deep initial overlap
  Material stiff = dmls::testing::steel();
  DemSettings settings;
  settings.time_step = 1e-6;  // far above the Rayleigh time of 190 GPa steel
  settings.gravity = {};
  try {
    DemSystem system(std::move(p), {stiff}, {}, settings);
    system.run(100);
    FAIL() << "no error";
  } catch (const SimulationError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("step"), std::string::npos) << text;
    EXPECT_NE(text.find("time step"), std::string::npos) << text;
  }
}

/// The message a pair stops with, run in one call or step by step: soft and overlapping, pushed
/// apart faster than a low speed limit while still in contact; or far apart and approaching at
/// 20 m/s, too deep in each other within one step.
std::string blow_up_message(bool approaching, bool step_by_step) {
  Particles p;
  const double speed = approaching ? 10.0 : 0.0;
  p.add({{0, 0, 0}, {speed, 0, 0}, {}, 15e-6, 7800.0, 0, 300.0});
  p.add({{approaching ? 131e-6 : 25e-6, 0, 0}, {-speed, 0, 0}, {}, 15e-6, 7800.0, 0, 300.0});
  DemSettings settings;
  settings.time_step = approaching ? 1e-6 : 1e-7;
  settings.gravity = {};
  settings.max_speed = approaching ? 1e9 : 0.05;
  DemSystem system(std::move(p), {approaching ? dmls::testing::steel() : soft_steel()}, {},
                   settings);
  try {
    for (int s = 0; s < 100; ++s) step_by_step ? system.step() : system.run(100);
  } catch (const SimulationError& error) {
    return error.what();
  }
  return "no error";
}

TEST(DemSystem, ARunStopsAtTheStepAndParticleThatStepByStepStopsAt) {
  // A run fuses the end of one step with the start of the next; a failure must still be reported
  // with the state at the end of the failing step.
  const std::string too_fast = blow_up_message(false, false);
  EXPECT_NE(too_fast.find("moves at"), std::string::npos) << too_fast;
  EXPECT_EQ(too_fast, blow_up_message(false, true));
  const std::string overlap = blow_up_message(true, false);
  EXPECT_NE(overlap.find("overlap reached"), std::string::npos) << overlap;
  EXPECT_NE(overlap.find("step 6 "), std::string::npos) << overlap;
  EXPECT_EQ(overlap, blow_up_message(true, true));
}

TEST(DemSystem, ParticlesLeavingTheDomainAreRemovedAtTheStepTheyLeaveWhateverTheSkin) {
  // Particle 1 falls at 1 m/s from z = 0 and crosses z = -1e-4 at t = 1e-4 s, in step 100 or
  // 101 (rounding). With the larger skin the lists are rebuilt only every 36 steps; removal
  // waiting for a rebuild would come at step 108.
  for (const double skin : {10e-6, 70e-6}) {
    Particles p;
    p.add({{0, 0, 0}, {0, 0, -1.0}, {}, 15e-6, 7800.0, 0, 300.0});
    p.add({{1e-3, 0, 0}, {}, {}, 15e-6, 7800.0, 0, 300.0});
    DemSettings settings;
    settings.time_step = 1e-6;
    settings.gravity = {};
    settings.skin = skin;
    settings.domain.low.z = -1e-4;
    DemSystem system(std::move(p), {soft_steel()}, {}, settings);
    system.run(200);
    ASSERT_EQ(system.departures().size(), 1u) << "skin " << skin;
    EXPECT_EQ(system.departures()[0].id, 1);
    EXPECT_GE(system.departures()[0].time, 1e-4 - 1e-12) << "skin " << skin;
    EXPECT_LE(system.departures()[0].time, 1.01e-4 + 1e-12) << "skin " << skin;
    EXPECT_EQ(system.particles().size(), 1u);
  }
}

/// Two spheres at rest on an incline below their sliding angle, far apart: ids 1 and 2.
DemSystem spheres_on_incline() {
  Particles p;
  p.add({{1e-3, 0, 15e-6}, {}, {}, 15e-6, 7800.0, 0, 300.0});
  p.add({{0, 0, 15e-6}, {}, {}, 15e-6, 7800.0, 0, 300.0});
  Material m = soft_steel();
  m.friction = 0.5;
  m.rolling_friction = 0.2;
  DemSettings settings;
  settings.time_step = 5e-7;
  settings.skin = 2e-6;
  settings.gravity = {9.81 * 0.2, 0, -9.81};
  std::vector<Wall> floor{{PlaneWall({0, 0, 0}, {0, 0, 1}), {}, kForever, 0}};
  return DemSystem(std::move(p), {m}, std::move(floor), settings);
}

Vec3 position_of(const DemSystem& system, std::int64_t id) {
  const Particles& p = system.particles();
  const auto at = std::find(p.id.begin(), p.id.end(), id);
  EXPECT_NE(at, p.id.end()) << "no particle " << id;
  return at == p.id.end() ? Vec3{} : p.position[static_cast<std::size_t>(at - p.id.begin())];
}

TEST(DemSystem, ADepartureLeavesTheOthersAsIfItHadNeverBeen) {
  // Two spheres held on an incline by their wall contacts' shear history, and a third far above
  // them that drifts out of the domain's +x face without moving half the skin: the lists lose it
  // without a build, and the two go on bit for bit as without it.
  const auto incline = [](bool with_leaver) {
    DemSystem alone = spheres_on_incline();
    Particles p = alone.particles();
    DemSettings settings = alone.settings();
    settings.domain.high.x = 2e-3;
    if (with_leaver) p.add({{2e-3 - 0.5e-6, 0, 1e-3}, {1e-3, 0, 0}, {}, 15e-6, 7800.0, 0, 300.0});
    Material m = soft_steel();
    m.friction = 0.5;
    m.rolling_friction = 0.2;
    std::vector<Wall> floor{{PlaneWall({0, 0, 0}, {0, 0, 1}), {}, kForever, 0}};
    return DemSystem(std::move(p), {m}, std::move(floor), settings);
  };
  DemSystem without = incline(false);
  DemSystem with = incline(true);
  without.run(4000);
  with.run(4000);
  ASSERT_EQ(with.departures().size(), 1u);
  EXPECT_EQ(with.departures()[0].id, 3);
  EXPECT_EQ(with.neighbors().builds(), without.neighbors().builds()) << "no build for it";
  for (const std::int64_t id : {1, 2}) {
    EXPECT_TRUE(position_of(with, id) == position_of(without, id)) << "particle " << id;
  }
  EXPECT_EQ(with.wall_contacts(), 2u);
}

TEST(DemSystem, ADepartureInTheStepAnotherCrossesHalfTheNearSkinReSelectsTheNearList) {
  // A drop renumbers the lists as they stand; the near list is re-selected only when some
  // particle that stays moved half the near skin, even in the step another one left.
  Particles p;
  p.add({{0.5e-3, 0.5e-3, 0.5e-3}, {0, 1.5, 0}, {}, 15e-6, 7800.0, 0, 300.0});  // 1.5 um a step
  p.add({{1e-3 - 0.1e-6, 0.5e-3, 0.5e-3}, {1.0, 0, 0}, {}, 15e-6, 7800.0, 0, 300.0});  // leaves
  p.add({{0.2e-3, 0.2e-3, 0.2e-3}, {}, {}, 15e-6, 7800.0, 0, 300.0});
  DemSettings settings;
  settings.time_step = 1e-6;
  settings.skin = 10e-6;  // half the near skin 1 um, half the skin 5 um
  settings.gravity = {};
  settings.domain.high = {1e-3, 1e-3, 1e-3};
  DemSystem system(std::move(p), {soft_steel()}, {}, settings);
  ASSERT_EQ(system.neighbors().selections(), 1u);
  system.step();
  ASSERT_EQ(system.departures().size(), 1u);
  EXPECT_EQ(system.neighbors().builds(), 1u);
  EXPECT_EQ(system.neighbors().selections(), 2u);
  EXPECT_TRUE(system.neighbors().selected_positions()[0] == system.particles().position[0]);
  system.step();  // 1.5 um since the selection, 3 um of the 5 since the build
  EXPECT_EQ(system.neighbors().builds(), 1u);
  EXPECT_EQ(system.neighbors().selections(), 3u);
}

TEST(DemSystem, RemovedParticlesDepartAndTheOthersKeepTheirContacts) {
  DemSystem kept = spheres_on_incline();
  kept.run(20000);
  DemSystem system = spheres_on_incline();
  system.run(10000);
  EXPECT_THROW(system.remove_particles({true}), std::invalid_argument);
  // The first in the arrays, so that the other is renumbered.
  const std::int64_t leaving = system.particles().id[0];
  system.remove_particles({true, false});
  ASSERT_EQ(system.particles().size(), 1u);
  ASSERT_EQ(system.departures().size(), 1u);
  EXPECT_EQ(system.departures()[0].id, leaving);
  EXPECT_EQ(system.departures()[0].time, system.time());
  system.run(10000);
  // The other, renumbered, kept its tangential spring: it moves as without the removal.
  const std::int64_t staying = 3 - leaving;
  EXPECT_EQ(position_of(system, staying), position_of(kept, staying));
}

TEST(DemSystem, AddedParticlesLeaveTheOthersTrajectoriesAlone) {
  DemSettings settings = settling_settings();
  settings.rebuilds_between_sorts = 0;  // the others keep their indices and list order
  DemSystem alone = falling_bed(settings);
  DemSystem joined = falling_bed(settings);
  alone.run(2000);
  joined.run(2000);
  ASSERT_GT(joined.contacts(), 200u);
  joined.add_particles({{{0.6e-3, 0.3e-3, 0.9e-3}, {}, {}, 15e-6, 7800.0, 0, 300.0}});
  alone.run(2000);
  joined.run(2000);
  const std::size_t n = alone.particles().size();
  ASSERT_EQ(joined.particles().size(), n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(joined.particles().position[i], alone.particles().position[i]) << "particle " << i;
  }
  EXPECT_LT(joined.particles().position[n].z, 0.9e-3 - 4e-6) << "the new particle falls";
}

/// Spheres of 30 um at rest, without gravity, and one plane wall moving at `velocity`.
DemSystem spheres_and_moving_plane(const std::vector<Vec3>& centres, const PlaneWall& plane,
                                   const Vec3& velocity) {
  Particles p;
  for (const Vec3& c : centres) p.add({c, {}, {}, 15e-6, 7800.0, 0, 300.0});
  DemSettings settings;
  settings.time_step = 1e-7;
  settings.skin = 10e-6;
  settings.gravity = {};
  std::vector<Wall> walls{{plane, velocity, kForever, 0}};
  return DemSystem(std::move(p), {soft_steel()}, std::move(walls), settings);
}

TEST(DemSystem, AMovingWallRenewsItsCandidatesNotTheNeighbourLists) {
  // A plate sliding along its own plane under spheres that hover 1 um above it: it moves half the
  // skin every 500 steps, which renews its candidates; the spheres do not move.
  std::vector<Vec3> centres;
  for (int k = 0; k < 10; ++k) centres.push_back({k * 100e-6, 0, 16e-6});
  DemSystem system =
      spheres_and_moving_plane(centres, PlaneWall({0, 0, 0}, {0, 0, 1}), {0.1, 0, 0});
  const std::size_t builds = system.neighbors().builds();
  system.run(5000);
  EXPECT_EQ(system.neighbors().builds(), builds);
  EXPECT_EQ(system.wall_contacts(), 0u);
  for (std::size_t i = 0; i < centres.size(); ++i) {
    EXPECT_TRUE(system.particles().position[i] == centres[i]) << i;
  }
}

TEST(DemSystem, AMovingWallMeetsEveryParticleInItsPath) {
  // A blade at 0.5 m/s towards spheres that start out of its reach and do not move until it comes:
  // every one must be pushed ahead of it, none passed through.
  std::vector<Vec3> centres;
  for (int k = 0; k < 6; ++k) centres.push_back({50e-6 + k * 80e-6, 0, 0});
  DemSystem system =
      spheres_and_moving_plane(centres, PlaneWall({0, 0, 0}, {1, 0, 0}), {0.5, 0, 0});
  system.run(10000);
  const double blade = 0.5 * system.time();
  ASSERT_GT(blade, centres.back().x);
  for (std::size_t i = 0; i < centres.size(); ++i) {
    EXPECT_GT(system.particles().position[i].x, blade + 14e-6) << "particle " << i;
  }
}

TEST(TimeStepCheck, WarnsAbove20AndRefusesAbove100PercentOfTheRayleighTime) {
  const Material m = soft_steel();
  // Rayleigh time of 30 um 15-5 PH spheres at 5 MPa: 3.24e-6 s.
  EXPECT_EQ(check_time_step(5e-7, {m}, 15e-6, {.impact_speed = 0.1}).verdict,
            TimeStepCheck::Verdict::fine);
  EXPECT_EQ(check_time_step(1e-6, {m}, 15e-6, {.impact_speed = 0.1}).verdict,
            TimeStepCheck::Verdict::warn);
  const TimeStepCheck refused = check_time_step(4e-6, {m}, 15e-6, {.impact_speed = 0.1});
  EXPECT_EQ(refused.verdict, TimeStepCheck::Verdict::refuse);
  EXPECT_NEAR(refused.rayleigh_time, 3.2428e-6, 1e-9);
  EXPECT_NE(refused.message.find("Rayleigh"), std::string::npos);
  EXPECT_THROW(check_time_step(0.0, {m}, 15e-6, {.impact_speed = 0.1}), std::invalid_argument);
}

}  // namespace
}  // namespace dmls::engine
