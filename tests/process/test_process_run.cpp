#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <string>
#include <utility>

#include "engine/process/process_run.hpp"
#include "support/engine_inputs.hpp"

namespace dmls::engine {
namespace {

/// A small bed of 30 um powder with contacts softened as the reference bed's.
ProcessSpec small_bed(SourceKind source) {
  ProcessSpec spec = dmls::testing::process_spec();
  spec.materials[0].mechanics_youngs_modulus = 5e6;
  spec.materials[0].latent_heat = 2.7e5;
  spec.bed.length = 0.45e-3;
  spec.bed.width = 0.3e-3;
  spec.bed.layer_thickness = 0.06e-3;
  spec.bed.wall_height = 0.2e-3;
  LaserSpec laser = dmls::testing::laser();
  laser.source = source;
  laser.power = 50.0;
  laser.spot_diameter = 100e-6;
  laser.scan.area = {0.05e-3, 0.4e-3, 0.05e-3, 0.25e-3};
  laser.scan.hatch = 0.05e-3;
  laser.scan.speed = 0.8;
  spec.stages = {DepositSpec{.settle_speed = 5e-3, .max_duration = 0.02}, dmls::testing::recoat(),
                 laser, HoldSpec{.duration = 1e-3}};
  return spec;
}

struct Recorder : ProcessObserver {
  int samples = 0;
  int snapshots = 0;
  std::vector<StageReport> reports;
  std::vector<double> times;
  void sample(const ProcessState& s) override {
    ++samples;
    times.push_back(s.time);
  }
  void snapshot(const ProcessState&) override { ++snapshots; }
  void stage_finished(const ProcessState&, const StageReport& r) override { reports.push_back(r); }
};

/// The books of a run of small_bed's cycle with a surface source: they close, and the source
/// shares eta P among particles and what falls on nothing while the beam is on: 4 lines of
/// 0.35 mm at 0.8 m/s (to the step's resolution of the beam-off turns).
void expect_surface_books_close(const ProcessRun& run) {
  const HeatLedger& books = run.ledger();
  EXPECT_GT(books.absorbed, 0.0);
  EXPECT_LT(std::abs(books.imbalance()), 1e-9 * books.absorbed);
  const double on_time = 4 * 0.35e-3 / 0.8;
  EXPECT_NEAR(books.absorbed + run.beam_missed(), 50.0 * on_time, 0.02 * 50.0 * on_time);
  EXPECT_GT(books.absorbed, 0.5 * 50.0 * on_time) << "most of the beam should hit powder";
}

TEST(ProcessRun, MakesAFlatLayerAndClosesTheEnergyBooks) {
  Recorder recorder;
  ProcessRun run(small_bed(SourceKind::gaussian), recorder);
  run.run_all();
  ASSERT_TRUE(run.finished());
  ASSERT_EQ(recorder.reports.size(), 4u);
  EXPECT_EQ(recorder.reports[0].type, "deposit");
  EXPECT_GT(recorder.reports[1].removed, 0u) << "the blade pushed no excess powder off";
  const Particles& p = run.particles();
  // What the blade guarantees: a particle whose centre was above its lower edge (the layer
  // height) was swept off, so every centre lies below it, give or take the soft contact's overlap
  // (a few per cent of a radius). A particle may sit on the surface with its centre just under the
  // edge, so tops reach up to a radius above the layer; few do: the 99th percentile of the tops
  // stays within half a radius.
  const double layer = 0.06e-3;
  const double radius = 15e-6;
  std::vector<double> tops;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT(p.position[i].z, layer + 0.05 * radius)
        << "particle " << p.id[i] << " at x = " << p.position[i].x << " lies above the layer";
    tops.push_back(p.position[i].z + p.radius[i]);
  }
  std::sort(tops.begin(), tops.end());
  EXPECT_LT(tops[tops.size() * 99 / 100], layer + 0.5 * radius);
  EXPECT_GT(p.size(), 150u);
  expect_surface_books_close(run);
  for (std::size_t k = 1; k < recorder.times.size(); ++k) {
    EXPECT_GE(recorder.times[k], recorder.times[k - 1]);
  }
}

TEST(ProcessRun, ARingBeamOnAMadeBedClosesTheEnergyBooks) {
  // The bed made once, then scanned by a ring of 100 um outside and 50 um inside: every watt of
  // eta P lands on a particle or is counted missed, and the books close.
  Recorder made;
  ProcessRun bed(small_bed(SourceKind::gaussian), made);
  while (bed.next_stage_type() != "laser") bed.run_stage();
  ProcessSpec spec = small_bed(SourceKind::ring);
  std::get<LaserSpec>(spec.stages[2]).ring_inner_diameter = 50e-6;
  Recorder recorder;
  ProcessRun run = ProcessRun::resume(spec, recorder, bed.particles(), bed.position());
  run.run_all();
  expect_surface_books_close(run);
}

/// Records each sample's time, stage and particle count.
struct StageSampleRecorder : ProcessObserver {
  struct Sample {
    double time;
    std::string stage;
    std::size_t particles;
  };
  std::vector<Sample> samples;
  std::vector<StageReport> reports;
  void sample(const ProcessState& s) override {
    samples.push_back({s.time, std::string(s.stage_type), s.particles.size()});
  }
  void stage_finished(const ProcessState&, const StageReport& r) override { reports.push_back(r); }
};

TEST(ProcessRun, EveryStageIsSampledAtItsStartWithTheWholeBed) {
  // The mechanical stages hand their particles to a DemSystem; a sample taken after that saw
  // none, and the time series of each deposit and recoat began an interval late.
  StageSampleRecorder recorder;
  ProcessRun run(small_bed(SourceKind::gaussian), recorder);
  run.run_all();
  ASSERT_EQ(recorder.reports.size(), 4u);
  std::size_t bed = 0;  // particles at the stage's start: the pour, then what each stage left
  for (const StageReport& stage : recorder.reports) {
    const auto first = std::find_if(recorder.samples.begin(), recorder.samples.end(),
                                    [&](const auto& s) { return s.stage == stage.type; });
    ASSERT_NE(first, recorder.samples.end()) << stage.type;
    EXPECT_EQ(first->time, stage.start_time) << stage.type;
    if (stage.type == "deposit") bed = stage.particles;  // nothing leaves during a pour
    EXPECT_EQ(first->particles, bed) << stage.type;
    bed = stage.particles;
  }
}

/// Records the hottest particle and the mean temperature at every sample.
struct CoolingRecorder : ProcessObserver {
  struct Sample {
    double time;
    double hottest;  ///< K
    double mean;     ///< K
  };
  std::vector<Sample> samples;
  std::vector<StageReport> reports;
  void sample(const ProcessState& s) override {
    const std::vector<double>& t = s.particles.temperature;
    samples.push_back({s.time, *std::max_element(t.begin(), t.end()),
                       std::accumulate(t.begin(), t.end(), 0.0) / static_cast<double>(t.size())});
  }
  void stage_finished(const ProcessState&, const StageReport& r) override { reports.push_back(r); }
};

TEST(ProcessRun, ACoolStageEndsOnTheFirstStepItsMeasureIsCool) {
  // One scanned bed; from the laser's end, a hold of 4 ms and cool stages of at most 4 ms take
  // the same steps, so a cool stage must end where the hold's history of its measure (the
  // hottest particle, the mean) first falls to its temperature, and run out its time when that
  // is never reached.
  Recorder made;
  ProcessSpec scanned = small_bed(SourceKind::gaussian);
  scanned.sample_interval = 2e-5;  // a sample every step or two of the holds below
  ProcessRun bed(scanned, made);
  while (bed.next_stage_type() != "hold") bed.run_stage();
  const auto after = [&](const StageSpec& last, CoolingRecorder& recorder) {
    ProcessSpec spec = scanned;
    spec.stages[3] = last;
    ProcessRun run =
        ProcessRun::resume(spec, recorder, bed.particles(), bed.position(), bed.ledger());
    run.run_stage();
    return run;
  };
  CoolingRecorder held;
  const ProcessRun hold = after(HoldSpec{.duration = 4e-3}, held);
  ASSERT_GT(held.samples.size(), 100u);
  const double step = held.reports.front().time_step;
  for (const CoolMeasure measure : {CoolMeasure::hottest, CoolMeasure::mean}) {
    SCOPED_TRACE(std::string(name_of(kCoolMeasures, measure)));
    const auto of = [&](const CoolingRecorder::Sample& sample) {
      return measure == CoolMeasure::hottest ? sample.hottest : sample.mean;
    };
    const double start = of(held.samples.front());
    const double end = of(held.samples.back());
    ASSERT_GT(start - end, 2.0) << "the bed should cool over the hold";
    const double target = 0.5 * (start + end);
    const auto first_cool = std::find_if(held.samples.begin(), held.samples.end(),
                                         [&](const auto& sample) { return of(sample) <= target; });
    ASSERT_NE(first_cool, held.samples.end());

    CoolingRecorder cooled;
    const ProcessRun cool = after(
        CoolSpec{.end_temperature = target, .max_duration = 4e-3, .measure = measure}, cooled);
    ASSERT_EQ(cooled.reports.size(), 1u);
    const StageReport& report = cooled.reports.front();
    EXPECT_EQ(report.type, "cool");
    EXPECT_LE(of(cooled.samples.back()), target);
    // Within the hold's sampling (a step or two) of where its history crossed the temperature.
    EXPECT_NEAR(report.end_time, first_cool->time, 2e-5 + step);
    EXPECT_LT(report.end_time - report.start_time, 4e-3 - 2e-5);
    EXPECT_NE(report.note.find("cooled to"), std::string::npos) << report.note;
    EXPECT_LT(std::abs(cool.ledger().imbalance()), 1e-9 * cool.ledger().absorbed);
  }

  // Below what the plate and the bed can reach: the whole 4 ms, as the hold.
  CoolingRecorder never;
  const ProcessRun longest = after(CoolSpec{.end_temperature = 1.0, .max_duration = 4e-3}, never);
  EXPECT_NEAR(never.reports.front().end_time - never.reports.front().start_time, 4e-3, 1e-12);
  EXPECT_NE(never.reports.front().note.find("mean still"), std::string::npos)
      << never.reports.front().note;
  // The same steps as the hold's: the same bed, to the bit.
  EXPECT_EQ(longest.particles().temperature, hold.particles().temperature);
}

TEST(ProcessRun, RosenthalHeatsTheScannedPowderAndResumeContinuesTheBed) {
  Recorder first;
  ProcessRun bed(small_bed(SourceKind::rosenthal), first);
  while (bed.next_stage_type() != "laser") bed.run_stage();
  Recorder second;
  ProcessRun run =
      ProcessRun::resume(small_bed(SourceKind::rosenthal), second, bed.particles(), bed.position());
  run.run_all();
  ASSERT_EQ(second.reports.size(), 2u);
  double peak = 0.0;
  for (const double t : run.particles().peak_temperature) peak = std::max(peak, t);
  EXPECT_GT(peak, 600.0);
  EXPECT_LE(peak, 1713.0 + 1e-9) << "the Rosenthal field is capped at the liquidus";
  EXPECT_GT(run.ledger().imposed, 0.0);
  EXPECT_LT(std::abs(run.ledger().imbalance()), 1e-9 * run.ledger().imposed);
}

/// Runs layer 1 and layer 2's deposit and recoat; returns the run before layer 2's laser and
/// the highest particle id of layer 1.
std::pair<ProcessRun, std::int64_t> second_layer_powder(bool mechanics_conduction,
                                                        Recorder& recorder) {
  ProcessSpec spec = small_bed(SourceKind::gaussian);
  spec.layers = 2;
  spec.mechanics_conduction = mechanics_conduction;
  ProcessRun run(spec, recorder);
  while (run.position().layer < 2) run.run_stage();
  const std::vector<std::int64_t>& ids = run.particles().id;
  const std::int64_t last_of_layer_one = *std::max_element(ids.begin(), ids.end());
  while (run.next_stage_type() != "laser") run.run_stage();
  return {std::move(run), last_of_layer_one};
}

TEST(ProcessRun, FreshPowderWarmsOnTheHotBedWhenMechanicsConductHeat) {
  Recorder on_record;
  Recorder off_record;
  const auto [on, last_old] = second_layer_powder(true, on_record);
  const auto [off, last_old_off] = second_layer_powder(false, off_record);
  ASSERT_EQ(last_old, last_old_off);
  const auto fresh_temperatures = [&](const Particles& p) {
    std::vector<double> t;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.id[i] > last_old) t.push_back(p.temperature[i]);
    }
    EXPECT_FALSE(t.empty());
    return t;
  };
  const double initial = small_bed(SourceKind::gaussian).powder.initial_temperature;
  for (const double t : fresh_temperatures(off.particles())) {
    ASSERT_EQ(t, initial) << "without conduction nothing warms the powder";
  }
  const std::vector<double> warmed = fresh_temperatures(on.particles());
  EXPECT_GT(*std::max_element(warmed.begin(), warmed.end()), initial + 1.0)
      << "the hot layer below heats the powder";
  EXPECT_NE(on_record.reports[4].note.find("heat conducted"), std::string::npos);
  EXPECT_EQ(on_record.reports[0].note.find("heat conducted"), std::string::npos)
      << "layer 1's deposit is isothermal: nothing to conduct";
  const HeatLedger& books = on.ledger();
  EXPECT_GT(books.lost_to_walls, off.ledger().lost_to_walls) << "the plate drains heat meanwhile";
  EXPECT_LT(std::abs(books.imbalance()), 1e-9 * books.absorbed);
}

TEST(ProcessRun, ALayerThinnerThanTheParticlesIsSweptOffAndTheRunStops) {
  struct Notes : ProcessObserver {
    std::vector<std::string> notes;
    void note(std::string_view text) override { notes.emplace_back(text); }
  } notes;
  ProcessSpec spec = small_bed(SourceKind::gaussian);
  spec.bed.layer_thickness = 25e-6;  // below the 30 um powder
  ProcessRun run(spec, notes);
  run.run_stage();
  // The laser over the empty plate would report a perfectly uniform bed: the recoat stops the run.
  try {
    run.run_stage();
    ADD_FAILURE() << "a particle was left under the blade";
  } catch (const SimulationError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("layer 1 recoat: the blade swept every particle off the bed (the "
                           "layer (25 um) is thinner than the largest particle (30 um))"),
              std::string::npos)
        << message;
  }
  ASSERT_EQ(notes.notes.size(), 1u);
  EXPECT_NE(notes.notes[0].find("thinner than the largest particle (30 um)"), std::string::npos)
      << notes.notes[0];
}

TEST(ProcessRun, ALaserBesideThePowderStopsTheRun) {
  Recorder recorder;
  ProcessSpec spec = small_bed(SourceKind::rosenthal);
  Particles p;
  p.add({.position = {0.1e-3, 0.1e-3, 15e-6},
         .radius = 15e-6,
         .density = 7800.0,
         .temperature = 300.0});
  std::get<LaserSpec>(spec.stages[2]).scan.area = {0.2e-3, 0.4e-3, 0.05e-3, 0.25e-3};
  spec.stages = {spec.stages[2]};
  ProcessRun run = ProcessRun::resume(spec, recorder, std::move(p), ProcessPosition{.layer = 1});
  try {
    run.run_stage();
    ADD_FAILURE() << "the laser ran over no powder";
  } catch (const SimulationError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("x 0.2..0.4 mm, y 0.05..0.25 mm); the bed holds 1 particles"),
              std::string::npos)
        << message;
  }
}

TEST(ProcessRun, RejectsInconsistentSpecs) {
  ProcessSpec spec = small_bed(SourceKind::gaussian);
  std::get<LaserSpec>(spec.stages[2]).scan.hatch = 0.0;
  Recorder r;
  EXPECT_THROW(ProcessRun(spec, r), std::invalid_argument);
  spec = small_bed(SourceKind::gaussian);
  std::get<LaserSpec>(spec.stages[2]).spot_diameter = 1e-3;
  EXPECT_THROW(ProcessRun(spec, r), std::invalid_argument);
  spec = small_bed(SourceKind::gaussian);
  std::get<LaserSpec>(spec.stages[2]).scan.area.x_max = 1e-3;
  EXPECT_THROW(ProcessRun(spec, r), std::invalid_argument);
  spec = small_bed(SourceKind::gaussian);
  std::get<LaserSpec>(spec.stages[2]).absorptivity = 1.5;
  EXPECT_THROW(ProcessRun(spec, r), std::invalid_argument);
}

/// What check_process_spec says of `spec` changed by `spoil`.
template <class Spoil>
std::string refusal(Spoil spoil) {
  ProcessSpec spec = small_bed(SourceKind::gaussian);
  spoil(spec);
  try {
    check_process_spec(spec);
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

TEST(ProcessRun, WhatTheUserChoosesHasNoDefaultAndIsRefusedWhileUnset) {
  EXPECT_EQ(refusal([](ProcessSpec&) {}), "");
  const auto laser = [](ProcessSpec& s) -> LaserSpec& { return std::get<LaserSpec>(s.stages[2]); };
  const std::pair<std::function<void(ProcessSpec&)>, const char*> unset[] = {
      {[](ProcessSpec& s) { s.materials = {Material{}}; }, "material density"},
      {[](ProcessSpec& s) { s.bed.width = kUnset; }, "bed length, width"},
      {[](ProcessSpec& s) { s.bed.plate_temperature = kUnset; }, "plate and initial powder"},
      {[](ProcessSpec& s) { s.powder.initial_temperature = kUnset; }, "plate and initial powder"},
      {[](ProcessSpec& s) { s.powder.sizes.reset(); }, "size distribution"},
      {[](ProcessSpec& s) { s.gravity = kUnset; }, "gravity"},
      {[](ProcessSpec& s) { s.mechanics_step = kUnset; }, "mechanics time step"},
      {[](ProcessSpec& s) { s.thermal_safety = kUnset; }, "thermal safety"},
      {[&](ProcessSpec& s) { laser(s).power = kUnset; }, "laser power"},
      {[&](ProcessSpec& s) { laser(s).absorptivity = kUnset; }, "absorptivity"},
      {[&](ProcessSpec& s) { laser(s).spot_diameter = kUnset; }, "spot diameter"},
      {[&](ProcessSpec& s) { laser(s).scan.hatch = kUnset; }, "hatch spacing"},
      {[&](ProcessSpec& s) { laser(s).scan.speed = kUnset; }, "scan speed"},
      {[&](ProcessSpec& s) { laser(s).scan.jump_speed = kUnset; }, "jump speed"},
      {[](ProcessSpec& s) { s.stages[0] = DepositSpec{}; }, "deposit needs"},
      {[](ProcessSpec& s) { s.stages[1] = RecoatSpec{}; }, "recoat needs"},
      {[](ProcessSpec& s) { s.stages[3] = HoldSpec{}; }, "hold duration"},
  };
  for (const auto& [spoil, named] : unset) {
    const std::string said = refusal(spoil);
    EXPECT_NE(said.find(named), std::string::npos) << named << ": " << said;
  }
}

}  // namespace
}  // namespace dmls::engine
