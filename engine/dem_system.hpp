#pragma once
// A discrete-element simulation: particles, their contacts, walls and gravity, advanced in time
// with velocity Verlet.
//
// DemSystem owns the state and the neighbour list and runs the kernels; it is the engine's unit of
// mechanics. Each step: half kick, drift, (rebuild the list if stale: remove particles that left
// the domain, reorder for locality, carry contact history over), forces, half kick. The contact
// model is chosen once (ContactModel) and the pair kernel is instantiated for it. Every kernel
// writes each output from one loop iteration only, so trajectories are bit-identical for any
// number of threads.
//
// Heat conduction can be switched on (DemSettings::conduction), as LIGGGHTS' fix
// heat/gran/conduction does: the contact kernels then also compute each contact's heat flow from
// the geometry the force already needed, and the second half kick advances every particle's
// enthalpy by forward Euler, exactly as the frozen-bed ThermalSolver does (ParticleHeat). The
// mechanics never read temperatures, so trajectories are the same with or without it. Coupled
// conduction uses each material's constant conductivity (temperature tables apply in the
// ThermalSolver only), walls with a fixed temperature conduct and the others are adiabatic.

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/contact/contact_coefficients.hpp"
#include "engine/contact/granular_model.hpp"
#include "engine/domain.hpp"
#include "engine/energy_budget.hpp"
#include "engine/material.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/pair_kernel.hpp"
#include "engine/particles.hpp"
#include "engine/thermal/conductance.hpp"
#include "engine/thermal/heat_ledger.hpp"
#include "engine/thermal/particle_heat.hpp"
#include "engine/thread_governor.hpp"
#include "engine/velocity_verlet.hpp"
#include "engine/wall_candidates.hpp"
#include "engine/wall_contacts.hpp"
#include "engine/wall_kernel.hpp"
#include "engine/walls/wall.hpp"

namespace dmls::engine {

struct DemSettings {
  double time_step = 1e-7;
  double skin = 0.0;  ///< neighbour skin; 0 picks half the smallest radius at the first build
  /// Skin of the near list the kernels scan, as a fraction of `skin` (neighbor_list.hpp), in
  /// (0, 1]; 1 scans every candidate. Only the cost depends on it, not the results.
  double near_skin_fraction = 0.2;
  Vec3 gravity{0.0, 0.0, -9.81};
  Domain domain;
  /// Blow-up guards: a step stops with SimulationError beyond these.
  double max_speed = 100.0;           ///< m/s
  double max_overlap_fraction = 0.5;  ///< of the smaller radius
  int rebuilds_between_sorts = 20;    ///< spatial reordering for cache locality; 0 disables
  /// Pair slots of one thread's force sweep, a power of two (SlotOrder::owner_ring in
  /// pair_slots.hpp): 8192 slots, 460 kB with conduction, stay in a core's cache beside the
  /// partners' data. Only the cost depends on it, not the results.
  std::size_t pair_ring_slots = 8192;
  /// Heat conduction over the contacts, every step; off, temperatures are left alone.
  bool conduction = false;
  ConductanceSettings conductance;
  /// The contact sub-models (contact_models.hpp): Hertz, restitution damping, tangential history
  /// and constant-torque rolling resistance unless chosen otherwise.
  ContactModelChoice contact;
  /// Threshold of Particles::time_sintering; NaN: each material's solidus (as ThermalSettings).
  double sintering_temperature = std::numeric_limits<double>::quiet_NaN();
  /// Runs of kFewestSteps or more advance in timed chunks whose thread count a ThreadGovernor
  /// chooses (one thread when the team is slower, on a busy machine); off, every step uses
  /// omp_get_max_threads(). Only the time taken depends on it.
  bool adapt_threads = true;
};

/// Thrown when a simulation becomes invalid (NaN, runaway speed, excessive overlap).
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A particle that left the domain.
struct Departure {
  double time = 0.0;
  std::int64_t id = 0;
  double mass = 0.0;
};

class DemSystem {
 public:
  /// Walls and particles refer to `materials` by index.
  DemSystem(Particles particles, std::vector<Material> materials, std::vector<Wall> walls,
            DemSettings settings);

  /// Adds particles (a pour); the existing ones keep their contact histories and forces, and
  /// move as they would have without the addition. Place the new ones clear of the others and of
  /// the walls: they start with their weight alone, and contacts act from the next step.
  void add_particles(const std::vector<ParticleState>& added);
  /// Removes the particles `leaving` flags (one flag per particle) as if they had left the domain
  /// at the end of the last step: counted in departures(), their enthalpy taken out of the heat
  /// books, the other particles' contact histories kept. Throws std::invalid_argument when the
  /// flags do not match the particles.
  void remove_particles(const std::vector<bool>& leaving);
  /// Advances `steps` time steps (in chunks on the governor's thread count, DemSettings).
  void run(std::int64_t steps);
  /// The governor of the thread count, to hand on to the next system of a process (its waits and
  /// choice carry over) or to take one over.
  const ThreadGovernor& governor() const { return governor_; }
  void set_governor(const ThreadGovernor& governor) { governor_ = governor; }
  void step();

  const Particles& particles() const { return particles_; }
  Particles& particles() { return particles_; }
  const DemSettings& settings() const { return settings_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const std::vector<Departure>& departures() const { return departures_; }
  double time() const { return time_; }
  std::int64_t steps_done() const { return steps_; }
  /// Particle-particle pairs in contact at the last force evaluation.
  std::size_t contacts() const;
  /// Particle-wall contacts at the last force evaluation.
  std::size_t wall_contacts() const;
  EnergyBudget energy() const;
  /// Where the conducted heat went since the system was made: `lost_to_walls` booked each step,
  /// `stored` measured from the particles' enthalpy now. Particles added or removed bring their
  /// enthalpy into or take it out of the opening balance. All zero without conduction.
  HeatLedger heat_ledger() const;

 private:
  /// What follows the forces of a block of particles in the same pass, while they are in cache:
  /// nothing (an evaluation outside a step), the step's second half kick, or that and the next
  /// step's first half kick and drift.
  enum class AfterForces { nothing, finish, finish_and_drift };
  IntegrationCheck compute_forces(AfterForces after = AfterForces::nothing);
  template <class Model, bool conduct, AfterForces after>
  IntegrationCheck run_kernels();
  /// The first half kick and drift of one particle, against the current lists.
  FirstHalfKick first_half();
  /// Hands the particles out for an integration pass; returns whether it runs in parallel.
  bool reset_integration_blocks();
  /// First half kick and drift in one pass; returns how the neighbour lists stand (ListState
  /// flags).
  int kick_and_drift();
  /// One step after its first half kick and drift: the clock, the lists' upkeep as the flags
  /// `lists` say, the forces and the second half kick (with `and_next` the next step's first
  /// half kick and drift too); checks the state is sane (finite, below the speed limit, overlaps
  /// below the guard) and returns the lists' flags after the drift.
  int finish_step(int lists, bool and_next);
  /// `steps` steps on omp_get_max_threads() threads.
  void run_steps(std::int64_t steps);
  /// Calls visit(wall index, candidate index, particle, touch) for every touch of an active wall
  /// with one of its candidates at the current positions (diagnostics and energy, not the force
  /// kernels).
  template <class Visit>
  void for_each_wall_touch(Visit&& visit) const {
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const Wall& wall = walls_[w];
      if (!wall.active(time_)) continue;
      visit_geometry(wall, [&](const auto& geometry) {
        WallTouches touches;
        const std::vector<std::uint32_t>& candidates = wall_candidates_.of(w);
        for (std::size_t c = 0; c < candidates.size(); ++c) {
          const std::uint32_t i = candidates[c];
          geometry.touch(particles_.position[i] - wall.translation(time_), particles_.radius[i],
                         touches);
          for (int t = 0; t < touches.count; ++t) visit(w, c, i, touches.items[t]);
        }
      });
    }
  }
  /// Where the deepest overlap is: the particle, its position and its partner (for messages).
  std::string deepest_overlap_site() const;
  void check_conduction_inputs() const;
  void check_thermal_step() const;
  void rebuild();
  /// Removes the particles outside the domain (departures()); the slot map of remove_where.
  std::vector<std::int64_t> remove_departures();
  /// Removes the particles that left the domain in the last step from the particles and the
  /// lists, without a build (NeighborList::drop): a recoat's overflow takes thousands, one or a
  /// few at a time, and a build for each cost more than the sweep itself.
  void drop_departures();
  /// Builds the neighbour list, pair slots and wall candidates; `slots` maps new to old indices.
  void build_lists(const std::vector<std::int64_t>& slots);
  /// Fresh pair slots for the near list just built or selected.
  void reset_pair_forces();
  void require_material(std::int32_t material, const char* owner) const;
  /// How far the farthest particle has moved since the neighbour lists were built.
  double largest_move_since_build() const;
  /// The wall kernels for the particles [begin, end), called by the thread that gathered them.
  template <class Model, bool conduct>
  WallKernelResult add_wall_forces(std::size_t begin, std::size_t end);
  /// Removes the particles for which leaving(i) holds (see remove_particles); returns the new
  /// index's old index, empty when none left.
  template <class Leaving>
  std::vector<std::int64_t> remove_where(Leaving leaving);
  std::vector<std::int64_t> sort_spatially();
  std::string failure_prefix() const;
  [[noreturn]] void report_not_finite(std::size_t i) const;
  [[noreturn]] void report_too_fast(std::size_t i) const;
  [[noreturn]] void report_overlap(double worst_overlap) const;

  Particles particles_;
  std::vector<Material> materials_;
  ContactTable table_;
  ContactModel model_;
  DemSettings settings_;
  NeighborList neighbors_;
  PairForces pair_forces_;
  BlockQueue pair_blocks_;
  static constexpr std::size_t kIntegrationBlock = 512;
  BlockQueue integration_blocks_;  ///< the first half kick and drift of a run's first step
  ThreadGovernor governor_{1};
  static constexpr std::size_t kGatherBlock = 512;
  BlockQueue gather_blocks_;  ///< the gather, the walls and the integration of the other steps
  /// Particles a one-thread force pass finishes at once, while they are in cache (a few hundred
  /// kB of their data).
  static constexpr std::size_t kFinishBatch = 512;
  static_assert(kFinishBatch % kPairBlock == 0, "a batch ends where a pair block ends");
  std::vector<Wall> walls_;
  WallCandidates wall_candidates_;
  std::vector<Departure> departures_;
  std::optional<ParticleHeat> heat_;  ///< with conduction only
  HeatLedger ledger_;
  double opening_enthalpy_ = 0.0;
  double wall_heat_flow_ = 0.0;  ///< W into the particles from walls, last force evaluation
  /// Per wall at a fixed temperature, per candidate: W into the particle, last evaluation.
  std::vector<std::vector<double>> wall_flows_;
  double worst_overlap_ = 0.0;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace dmls::engine
