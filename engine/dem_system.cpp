#include "dem_system.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <sstream>

#include "engine/conduction_stability.hpp"
#include "engine/energy_budget.hpp"
#include "engine/parallel.hpp"
#include "engine/spatial_order.hpp"
#include "engine/velocity_verlet.hpp"
#include "engine/wall_candidates.hpp"

namespace dmls::engine {

namespace {

double default_skin(const Particles& particles) {
  if (particles.empty()) return 1e-6;
  return 0.5 * *std::min_element(particles.radius.begin(), particles.radius.end());
}

NeighborList make_neighbor_list(const DemSettings& settings, const Particles& particles) {
  if (!(settings.near_skin_fraction > 0.0 && settings.near_skin_fraction <= 1.0)) {
    throw std::invalid_argument("the near-list skin fraction must be in (0, 1]");
  }
  const double skin = settings.skin > 0.0 ? settings.skin : default_skin(particles);
  return NeighborList(skin, skin * settings.near_skin_fraction);
}

}  // namespace

DemSystem::DemSystem(Particles particles, std::vector<Material> materials, std::vector<Wall> walls,
                     DemSettings settings)
    : particles_(std::move(particles)),
      materials_(checked_materials(std::move(materials))),
      table_(materials_, settings.conductance, settings.contact),
      model_(compose_contact_model(settings.contact, table_.has_rolling_friction())),
      settings_(settings),
      neighbors_(make_neighbor_list(settings, particles_)),
      walls_(std::move(walls)) {
  if (!(settings_.time_step > 0.0)) throw std::invalid_argument("time step must be positive");
  if (!std::has_single_bit(settings_.pair_ring_slots)) {
    throw std::invalid_argument("pair_ring_slots must be a power of two");
  }
  for (const std::int32_t m : particles_.material) require_material(m, "a particle");
  for (const Wall& wall : walls_) require_material(wall.material, "a wall");
  if (settings_.conduction) {
    check_conduction_inputs();
    heat_.emplace(materials_, settings_.sintering_temperature);
    opening_enthalpy_ = heat_->enthalpy(particles_);
  }
  rebuild();
  compute_forces();
  if (worst_overlap_ > settings_.max_overlap_fraction) report_overlap(worst_overlap_);
}

void DemSystem::add_particles(const std::vector<ParticleState>& added) {
  const std::size_t before = particles_.size();
  for (const ParticleState& state : added) {
    require_material(state.material, "a particle");
    particles_.add(state);
    if (heat_) opening_enthalpy_ += heat_->enthalpy(particles_, particles_.size() - 1);
  }
  std::vector<std::int64_t> slots(particles_.size(), -1);
  for (std::size_t i = 0; i < before; ++i) slots[i] = static_cast<std::int64_t>(i);
  build_lists(slots);
  // Not a new force evaluation: it would advance the existing contacts' shear history a second
  // time within the step. The others' forces stand; the new particles start with their weight.
  for (std::size_t i = before; i < particles_.size(); ++i) {
    particles_.force[i] = settings_.gravity * particles_.mass[i];
  }
}

void DemSystem::run(std::int64_t steps) {
  if (steps <= 0) return;
  if (!settings_.adapt_threads) {
    run_steps(steps);
    return;
  }
  // Small systems (whose kernels mostly run serially) are not timed: they run on the governor's
  // choice as it stands.
  const bool timed = static_cast<std::int64_t>(particles_.size()) >= kMinParallelLoop;
  run_governed(governor_, steps, timed, [this](std::int64_t chunk) { run_steps(chunk); });
}

void DemSystem::run_steps(std::int64_t steps) {
  // Between two steps of one run the second half kick of the first and the first half kick and
  // drift of the next are one pass over the particles (the forces are the same), and that pass
  // is made on each block of particles as soon as its forces are complete, while they are in
  // cache. The state between runs is that of a whole step.
  int lists = kick_and_drift();
  for (std::int64_t s = 0; s < steps; ++s) lists = finish_step(lists, s + 1 < steps);
}

void DemSystem::step() {
  run(1);
}

int DemSystem::finish_step(int lists, bool and_next) {
  time_ += settings_.time_step;
  ++steps_;
  if (has(lists, ListState::stale)) {
    rebuild();
  } else {
    if (has(lists, ListState::departed)) drop_departures();
    // A moving wall (a recoater blade) needs new candidates; the particles' lists do not.
    if (wall_candidates_.moved_half_skin(walls_, time_, neighbors_.skin())) {
      // A particle stays within half the skin of where it was at the build, so from now on it
      // may move half the skin plus the largest move so far, and the wall half the skin: with
      // the reach grown by that largest move, a particle outside it cannot reach the wall before
      // the candidates or the lists are renewed.
      wall_candidates_.find(walls_, particles_, time_,
                            neighbors_.skin() + largest_move_since_build(), {});
      if (settings_.conduction) check_thermal_step();
    }
    if (has(lists, ListState::near_stale)) {
      neighbors_.select_near(particles_);
      reset_pair_forces();
    }
  }
  const IntegrationCheck check =
      compute_forces(and_next ? AfterForces::finish_and_drift : AfterForces::finish);
  if (settings_.conduction) ledger_.lost_to_walls -= wall_heat_flow_ * settings_.time_step;
  const std::size_t count = particles_.size();
  if (check.first_not_finite < count) report_not_finite(check.first_not_finite);
  if (check.first_too_fast < count) report_too_fast(check.first_too_fast);
  if (worst_overlap_ > settings_.max_overlap_fraction) {
    if (and_next) undo_first_half_kick(particles_, settings_.time_step);
    report_overlap(worst_overlap_);
  }
  return check.lists;
}

FirstHalfKick DemSystem::first_half() {
  const double skin = neighbors_.skin();
  const double near_skin = neighbors_.near_skin();
  return {particles_,          neighbors_.built_positions(), neighbors_.selected_positions(),
          settings_.time_step, 0.25 * skin * skin,           0.25 * near_skin * near_skin,
          settings_.domain};
}

bool DemSystem::reset_integration_blocks() {
  const std::size_t count = particles_.size();
  const bool parallel = static_cast<std::int64_t>(count) >= kMinParallelLoop;
  integration_blocks_.reset(count, kIntegrationBlock, parallel ? omp_get_max_threads() : 1);
  return parallel;
}

int DemSystem::kick_and_drift() {
  if (neighbors_.built_positions().size() != particles_.size()) {
    return static_cast<int>(ListState::stale);
  }
  const FirstHalfKick kick_and_drift_one = first_half();
  int state = 0;
  const bool parallel = reset_integration_blocks();
#pragma omp parallel if (parallel) reduction(| : state)
  integration_blocks_.run([&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) state |= kick_and_drift_one(i);
  });
  return state;
}

IntegrationCheck DemSystem::compute_forces(AfterForces after) {
  return std::visit(
      [&](const auto& model) {
        using Model = std::decay_t<decltype(model)>;
        const auto with = [&]<bool conduct>() {
          switch (after) {
            case AfterForces::nothing:
              return run_kernels<Model, conduct, AfterForces::nothing>();
            case AfterForces::finish:
              return run_kernels<Model, conduct, AfterForces::finish>();
            case AfterForces::finish_and_drift:
              break;
          }
          return run_kernels<Model, conduct, AfterForces::finish_and_drift>();
        };
        return settings_.conduction ? with.template operator()<true>()
                                    : with.template operator()<false>();
      },
      model_);
}

template <class Model, bool conduct, DemSystem::AfterForces after>
IntegrationCheck DemSystem::run_kernels() {
  Particles& p = particles_;
  wall_flows_.resize(walls_.size());
  std::size_t wall_work = 0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (!walls_[w].active(time_)) continue;
    wall_work += wall_candidates_.of(w).size();
    if (conduct && walls_[w].temperature) wall_flows_[w].resize(wall_candidates_.of(w).size());
  }
  double worst = 0.0;
  bool exhausted = false;
  const FirstHalfKick next = first_half();
  int lists = 0;
  std::size_t first_not_finite = p.size();
  std::size_t first_too_fast = p.size();
  const bool parallel = static_cast<std::int64_t>(p.size() + wall_work) >= kMinParallelLoop;
  const int team = parallel ? omp_get_max_threads() : 1;
  // A block's gather, walls and integration (its second half kick, and the next step's first
  // with the drift): once its pairs and those of every lower particle are done.
  const auto finish = [&]<SlotOrder order>(std::size_t begin, std::size_t end,
                                           IntegrationCheck& check) {
    gather_pairs<Model::has_rolling, conduct, order>(p, neighbors_, pair_forces_, begin, end);
    const WallKernelResult walls = add_wall_forces<Model, conduct>(begin, end);
    if constexpr (after != AfterForces::nothing) {
      second_half_kick<conduct, after == AfterForces::finish_and_drift>(
          p, begin, end, settings_.time_step, settings_.max_speed, conduct ? &*heat_ : nullptr,
          next, check);
    }
    return walls;
  };
  if (team == 1) {
    // One pass in the particles' order: after every kFinishBatch particles, those evaluated are
    // finished while they are in cache. Their forces are complete (a pair's owner is its lower
    // index) and no later block reads them (a block reads its own particles and higher ones), so
    // the results are those of two passes, bit for bit. The slots in the owner ring: each block
    // writes one contiguous run, where the partner order scattered its writes over lines not yet
    // in cache, and the gather reads back slots written moments before, in a ring that stays in
    // cache however large the bed.
    pair_forces_.arrange(SlotOrder::owner_ring, neighbors_, kFinishBatch,
                         settings_.pair_ring_slots);
    IntegrationCheck check{0, p.size(), p.size()};
    BlockContacts found;
    std::size_t finished = 0;
    for (std::size_t begin = 0; begin < p.size(); begin += kPairBlock) {
      const std::size_t end = std::min(begin + kPairBlock, p.size());
      worst = evaluate_pair_block<Model, conduct, SlotOrder::owner_ring>(
          p, table_, settings_.time_step, neighbors_, pair_forces_, settings_.conductance.model,
          settings_.gravity, found, begin, end, p.size(), worst);
      if (end - finished < kFinishBatch && end < p.size()) continue;
      const WallKernelResult walls =
          finish.template operator()<SlotOrder::owner_ring>(finished, end, check);
      worst = std::max(worst, walls.worst_overlap);
      exhausted = exhausted || walls.slots_exhausted;
      finished = end;
    }
    lists = check.lists;
    first_not_finite = check.first_not_finite;
    first_too_fast = check.first_too_fast;
  } else {
    // A team: the pair kernel, one barrier, then the gather, walls and integration in blocks,
    // each thread first on the particles of its share as in the integration (see BlockQueue),
    // woken once per evaluation. The slots in the partner order: a thread's blocks write mostly
    // the runs of its own share's particles, and its gather reads one contiguous run each.
    pair_forces_.arrange(SlotOrder::by_partner, neighbors_, kFinishBatch,
                         settings_.pair_ring_slots);
    pair_blocks_.reset(p.size(), kPairBlock, team);
    gather_blocks_.reset(p.size(), kGatherBlock, team);
    // clang-format off
#pragma omp parallel reduction(max : worst) reduction(| : lists) reduction(|| : exhausted) \
    reduction(min : first_not_finite, first_too_fast)
    // clang-format on
    {
      worst = evaluate_pairs<Model, conduct, SlotOrder::by_partner>(
          p, table_, settings_.time_step, neighbors_, pair_forces_, settings_.conductance.model,
          settings_.gravity, pair_blocks_);
      IntegrationCheck mine{0, p.size(), p.size()};
      gather_blocks_.run([&](std::size_t begin, std::size_t end) {
        const WallKernelResult walls =
            finish.template operator()<SlotOrder::by_partner>(begin, end, mine);
        worst = std::max(worst, walls.worst_overlap);
        exhausted = exhausted || walls.slots_exhausted;
      });
      lists = mine.lists;
      first_not_finite = mine.first_not_finite;
      first_too_fast = mine.first_too_fast;
    }
  }
  if (exhausted) {
    throw SimulationError(
        "a particle touches more wall features at once than the engine "
        "tracks; the wall geometry is probably degenerate");
  }
  worst_overlap_ = worst;
  wall_heat_flow_ = 0.0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (conduct && walls_[w].active(time_) && walls_[w].temperature)
      wall_heat_flow_ += deterministic_sum(wall_flows_[w]);
  }
  wall_candidates_.finish_step();
  return {lists, first_not_finite, first_too_fast};
}

template <class Model, bool conduct>
WallKernelResult DemSystem::add_wall_forces(std::size_t begin, std::size_t end) {
  WallKernelResult total;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    if (!wall.active(time_)) continue;
    const std::vector<std::uint32_t>& candidates = wall_candidates_.of(w);
    const WallKernelResult result = visit_geometry(wall, [&](const auto& geometry) {
      using Geometry = std::decay_t<decltype(geometry)>;
      const WallView<Geometry> view{geometry, wall.translation(time_), wall.velocity,
                                    wall.material};
      if constexpr (conduct) {
        if (wall.temperature) {
          const WallConduction heat{*wall.temperature, settings_.conductance.model,
                                    &wall_flows_[w]};
          return engine::add_wall_forces<Model, true>(particles_, table_, settings_.time_step, view,
                                                      candidates, wall_candidates_.history(w), heat,
                                                      begin, end);
        }
      }
      return engine::add_wall_forces<Model, false>(particles_, table_, settings_.time_step, view,
                                                   candidates, wall_candidates_.history(w), {},
                                                   begin, end);
    });
    total.slots_exhausted = total.slots_exhausted || result.slots_exhausted;
    total.worst_overlap = std::max(total.worst_overlap, result.worst_overlap);
  }
  return total;
}

double DemSystem::largest_move_since_build() const {
  const std::vector<Vec3>& built = neighbors_.built_positions();
  double largest = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    largest = std::max(largest, norm2(particles_.position[i] - built[i]));
  }
  return std::sqrt(largest);
}

std::string DemSystem::failure_prefix() const {
  std::ostringstream message;
  message << "simulation stopped at step " << steps_ << " (t = " << time_ << " s): ";
  return message.str();
}

void DemSystem::report_not_finite(std::size_t i) const {
  throw SimulationError(failure_prefix() + "particle " + std::to_string(particles_.id[i]) +
                        " has a non-finite position or velocity; the time step is probably too "
                        "large");
}

void DemSystem::report_too_fast(std::size_t i) const {
  std::ostringstream message;
  message << failure_prefix() << "particle " << particles_.id[i] << " moves at "
          << norm(particles_.velocity[i]) << " m/s, above the limit of " << settings_.max_speed
          << " m/s; the time step is probably too large";
  throw SimulationError(message.str());
}

void DemSystem::report_overlap(double worst_overlap) const {
  std::ostringstream message;
  message << failure_prefix() << "an overlap reached " << worst_overlap * 100.0
          << " % of a particle radius (limit " << settings_.max_overlap_fraction * 100.0 << " %), "
          << deepest_overlap_site()
          << "; the time step is too large or the contacts too soft for the load";
  throw SimulationError(message.str());
}

std::string DemSystem::deepest_overlap_site() const {
  const Particles& p = particles_;
  double deepest = -1.0;
  std::string site;
  const auto consider = [&](double fraction, std::size_t i, const std::string& partner) {
    if (fraction <= deepest) return;
    deepest = fraction;
    std::ostringstream where;
    where << "particle " << p.id[i] << " at (" << p.position[i].x << ", " << p.position[i].y << ", "
          << p.position[i].z << ") m against " << partner;
    site = where.str();
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t pair = neighbors_.first[i]; pair < neighbors_.first[i + 1]; ++pair) {
      const std::uint32_t j = neighbors_.partner[pair];
      const double overlap = p.radius[i] + p.radius[j] - norm(p.position[i] - p.position[j]);
      consider(overlap / std::min(p.radius[i], p.radius[j]), i,
               "particle " + std::to_string(p.id[j]));
    }
  }
  for_each_wall_touch([&](std::size_t w, std::size_t, std::uint32_t i, const WallTouch& touch) {
    consider((p.radius[i] - touch.distance) / p.radius[i], i, "wall " + std::to_string(w));
  });
  return site;
}

std::vector<std::int64_t> DemSystem::remove_departures() {
  return remove_where(
      [&](std::size_t i) { return !settings_.domain.contains(particles_.position[i]); });
}

void DemSystem::drop_departures() {
  const std::size_t before = particles_.size();
  const std::vector<std::int64_t> kept = remove_departures();
  if (particles_.size() == before) return;
  neighbors_.drop(particles_, kept);
  wall_candidates_.drop(kept);
  reset_pair_forces();
}

void DemSystem::rebuild() {
  std::vector<std::int64_t> slots = remove_departures();
  if (settings_.rebuilds_between_sorts > 0 &&
      neighbors_.builds() % static_cast<std::size_t>(settings_.rebuilds_between_sorts) == 0) {
    const std::vector<std::int64_t> sorted = sort_spatially();
    if (slots.empty()) {
      slots = sorted;
    } else {  // removal, then reordering: compose the two slot maps
      std::vector<std::int64_t> composed(sorted.size());
      for (std::size_t i = 0; i < sorted.size(); ++i) {
        composed[i] = slots[static_cast<std::size_t>(sorted[i])];
      }
      slots = std::move(composed);
    }
  }
  build_lists(slots);
}

void DemSystem::build_lists(const std::vector<std::int64_t>& slots) {
  neighbors_.build(particles_, slots);
  reset_pair_forces();
  wall_candidates_.find(walls_, particles_, time_, neighbors_.skin(), slots);
  if (settings_.conduction) check_thermal_step();
}

void DemSystem::reset_pair_forces() {
  pair_forces_.reset(neighbors_, table_.has_rolling_friction(), settings_.conduction);
}

void DemSystem::require_material(std::int32_t material, const char* owner) const {
  if (material < 0 || static_cast<std::size_t>(material) >= materials_.size()) {
    throw std::invalid_argument(std::string(owner) + " refers to a material that does not exist");
  }
}

void DemSystem::check_conduction_inputs() const {
  for (std::size_t m = 0; m < materials_.size(); ++m) {
    if (materials_[m].conductivity_table.empty()) continue;
    throw std::invalid_argument(
        "material " + std::to_string(m) +
        " has a conductivity table, but conduction coupled with mechanics uses one constant "
        "conductivity per material; tables apply in frozen-bed thermal stages only");
  }
}

void DemSystem::check_thermal_step() const {
  std::vector<ConductingWall> conducting;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    if (!wall.temperature || !wall.active(time_)) continue;
    conducting.push_back({&wall, wall.translation(time_), &wall_candidates_.of(w)});
  }
  const ConductionLimit limit =
      conduction_limit(particles_, neighbors_, table_, settings_.conductance.model,
                       settings_.max_overlap_fraction, conducting, *heat_);
  if (settings_.time_step <= limit.time_step) return;
  std::ostringstream message;
  message << "heat conduction: the time step " << settings_.time_step
          << " s exceeds the explicit stability limit m c / sum(h) = " << limit.time_step
          << " s of particle " << particles_.id[limit.critical] << " (at step " << steps_
          << ", counting each neighbour at the deepest overlap it can reach before the next "
             "list rebuild); use a smaller time step or skin, or the area correction";
  throw SimulationError(message.str());
}

HeatLedger DemSystem::heat_ledger() const {
  if (!heat_) return {};
  HeatLedger books = ledger_;
  books.stored = heat_->enthalpy(particles_) - opening_enthalpy_;
  return books;
}

void DemSystem::remove_particles(const std::vector<bool>& leaving) {
  if (leaving.size() != particles_.size()) {
    throw std::invalid_argument("DemSystem::remove_particles: " + std::to_string(leaving.size()) +
                                " flags for " + std::to_string(particles_.size()) + " particles");
  }
  const std::vector<std::int64_t> slots = remove_where([&](std::size_t i) { return leaving[i]; });
  if (particles_.size() < leaving.size()) build_lists(slots);
}

template <class Leaving>
std::vector<std::int64_t> DemSystem::remove_where(Leaving leaving) {
  const std::size_t n = particles_.size();
  std::vector<bool> keep(n, true);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!leaving(i)) continue;
    keep[i] = false;
    any = true;
    if (heat_) opening_enthalpy_ -= heat_->enthalpy(particles_, i);
    departures_.push_back({time_, particles_.id[i], particles_.mass[i]});
  }
  if (!any) return {};
  std::vector<std::int64_t> slots;
  slots.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) slots.push_back(static_cast<std::int64_t>(i));
  }
  particles_.keep_only(keep);
  return slots;
}

std::vector<std::int64_t> DemSystem::sort_spatially() {
  double max_radius = 0.0;
  for (const double r : particles_.radius) max_radius = std::max(max_radius, r);
  const std::vector<std::size_t> order =
      z_order(particles_.position, std::max(2.0 * max_radius + neighbors_.skin(), 1e-300));
  particles_.permute(order);
  return {order.begin(), order.end()};
}

std::size_t DemSystem::wall_contacts() const {
  return wall_candidates_.active_contacts();
}

std::size_t DemSystem::contacts() const {
  return static_cast<std::size_t>(
      std::count(pair_forces_.touching.begin(), pair_forces_.touching.end(), std::uint8_t{1}));
}

EnergyBudget DemSystem::energy() const {
  std::vector<WallSpring> springs;
  for_each_wall_touch(
      [&](std::size_t w, std::size_t candidate, std::uint32_t i, const WallTouch& touch) {
        const double overlap = particles_.radius[i] - touch.distance;
        if (overlap <= 0.0) return;
        springs.push_back({i, walls_[w].material, overlap,
                           wall_candidates_.history(w).previous(candidate, touch.feature)});
      });
  return energy_budget(particles_, settings_.gravity, neighbors_, table_, model_, springs);
}

}  // namespace dmls::engine
