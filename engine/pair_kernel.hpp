#pragma once
// The particle-particle contact kernel: one evaluation per pair of the half neighbour list.
//
// Particles are taken in blocks: the block's pairs in contact are found first, then evaluated in
// one loop, each storing its force and torque lever in the pair's slot; each particle of the block
// then sums the slots of its own pairs (where it is the lower index) while they are in cache, and
// the gather kernel later adds, for each particle, the slots where it is the partner. A pair's
// owner is its lower index, so a particle's forces are complete as soon as the blocks up to its
// own are done: the gather may follow the pair blocks in the same pass (DemSystem). Pairs no
// longer in contact lose their tangential history (the contact has ended).
//
// With heat conduction (a template flag, so the mechanics-only kernel is unchanged and the choice
// is made once per kernel) each contact also stores its heat flow h (T_j - T_i) into i, with
// h = conductivity * g from the distance the force already needed (conductance.hpp). Like
// LIGGGHTS' heat/gran/conduction this uses one constant conductivity per material; temperature
// tables apply in the frozen-bed ThermalSolver only.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/block_queue.hpp"
#include "engine/contact/granular_model.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/pair_slots.hpp"
#include "engine/parallel.hpp"
#include "engine/particles.hpp"
#include "engine/thermal/conductance.hpp"

namespace dmls::engine {

/// The pairs in contact among the own pairs of a block of particles, in list order, and what
/// their evaluation gives. Finding them first, without a branch, and evaluating them in a second,
/// branch-free loop over contiguous arrays lets the compiler evaluate several contacts at once in
/// vector registers; the unpredictable "touching or not" test (about half the listed pairs touch)
/// stays out of that loop.
class BlockContacts {
 public:
  std::vector<std::uint32_t> pair;   ///< the pair slot of each contact
  std::vector<std::uint32_t> first;  ///< contacts of the block's k-th particle start at first[k]
  std::vector<Vec3> force, lever, rolling, shear;
  std::vector<double> heat, relative_overlap;

  std::uint32_t size() const { return first.back(); }

  /// Collects the contacts of particles [begin, end); clears the slots (in the order `order`) of
  /// contacts that ended.
  template <bool with_rolling, bool conduct, SlotOrder order>
  void collect(const Particles& p, NeighborList& list, PairForces& out, std::size_t begin,
               std::size_t end) {
    const std::uint32_t slots_begin = list.first[begin];
    const std::uint32_t slots = list.first[end] - slots_begin;
    mark_touching(p, list, slots_begin, slots);
    forget_ended<with_rolling, conduct, order>(list, out, slots_begin, slots);
    // Raw pointers: the byte arrays may alias anything, and the compiler would reload every
    // vector's data pointer at each slot.
    // One flat loop over the block's slots, not one short loop per particle: the particles' pair
    // counts vary (2 to 6), and the exit of each short loop was a mispredicted branch.
    const std::uint8_t* now = touches.data();
    pair.resize(slots);
    found_before.resize(slots + 1);
    std::uint32_t* pairs = pair.data();
    std::uint32_t* before = found_before.data();
    std::uint32_t found = 0;
    for (std::uint32_t s = 0; s < slots; ++s) {
      before[s] = found;
      pairs[found] = slots_begin + s;
      found += now[s];
    }
    before[slots] = found;
    const std::uint32_t* row = list.first.data();
    first.resize(end - begin + 1);
    for (std::size_t i = begin; i <= end; ++i) first[i - begin] = before[row[i] - slots_begin];
    for (std::vector<Vec3>* v : {&force, &lever, &shear}) v->resize(found);
    if (with_rolling) rolling.resize(found);
    heat.resize(conduct ? found : 0);
    relative_overlap.resize(found);
  }

 private:
  /// touches[s] = 1 if the pair in slot slots_begin + s is in contact: one vector loop over the
  /// block's slots.
  void mark_touching(const Particles& p, const NeighborList& list, std::uint32_t slots_begin,
                     std::uint32_t slots) {
    touches.resize(slots);
    const std::uint32_t* owners = list.owner.data() + slots_begin;
    const std::uint32_t* partners = list.partner.data() + slots_begin;
#pragma GCC ivdep
    for (std::uint32_t s = 0; s < slots; ++s) {
      const std::uint32_t i = owners[s];
      const std::uint32_t j = partners[s];
      const double reach = p.radius[i] + p.radius[j];
      touches[s] = norm2(p.position[i] - p.position[j]) < reach * reach ? 1 : 0;
    }
  }

  /// Pairs that touched at the last evaluation and no longer do lose their history and forces.
  template <bool with_rolling, bool conduct, SlotOrder order>
  void forget_ended(NeighborList& list, PairForces& out, std::uint32_t slots_begin,
                    std::uint32_t slots) const {
    std::uint8_t* was = out.touching.data() + slots_begin;
    for (std::uint32_t s = 0; s < slots; ++s) {
      if (was[s] > touches[s]) {  // rare: the contact has just ended
        const std::uint32_t pair = slots_begin + s;
        list.shear[pair] = {};
        const std::uint32_t at = out.slot_of_pair<order>(list)[pair];
        out.force[at] = out.lever[at] = {};
        if (with_rolling) out.rolling[at] = {};
        if (conduct) out.heat[at] = 0.0;
      }
      was[s] = touches[s];
    }
  }

  std::vector<std::uint8_t> touches;        ///< per slot of the block
  std::vector<std::uint32_t> found_before;  ///< per slot of the block: contacts found before it
};

/// Evaluates the contacts `found` collected into its arrays (the new shear history included).
template <class Model, bool conduct>
void evaluate_contacts(const Particles& p, const ContactTable& table, double dt,
                       const NeighborList& list, ConductanceModel conductance,
                       BlockContacts& found) {
  const std::uint32_t contacts = found.size();
#pragma GCC ivdep
  for (std::uint32_t c = 0; c < contacts; ++c) {
    const std::uint32_t pair = found.pair[c];
    const std::uint32_t i = list.owner[pair];
    const std::uint32_t j = list.partner[pair];
    Vec3 separation = p.position[i] - p.position[j];
    const double ri = p.radius[i];
    const double rj = p.radius[j];
    const double reach = ri + rj;
    const double distance = std::sqrt(norm2(separation));
    const double mi = p.mass[i];
    const double mj = p.mass[j];
    // 1 / distance, R* = ri rj / reach and m* = mi mj / (mi + mj) from a single division.
    const double reciprocal = 1.0 / (distance * reach * (mi + mj));
    ContactKinematics q;
    q.normal = separation * (reach * (mi + mj) * reciprocal);
    q.overlap = reach - distance;
    q.effective_radius = ri * rj * distance * (mi + mj) * reciprocal;
    q.effective_mass = mi * mj * distance * reach * reciprocal;
    q.relative_velocity = p.velocity[i] - p.velocity[j];
    q.spin_sum = p.angular_velocity[i] * ri + p.angular_velocity[j] * rj;
    q.relative_spin = p.angular_velocity[i] - p.angular_velocity[j];
    const ContactCoefficients& k = table(p.material[i], p.material[j]);
    Vec3 shear = list.shear[pair];
    ContactForce f = Model::evaluate(k, q, dt, shear);
    found.shear[c] = shear;
    found.force[c] = f.force;
    found.lever[c] = cross(q.normal, f.tangential);
    if (Model::has_rolling) found.rolling[c] = f.rolling_torque;
    if constexpr (conduct) {
      const double g = pair_contact_length(conductance, ri, rj, distance, k.overlap_scale);
      found.heat[c] = k.conductivity * g * (p.temperature[j] - p.temperature[i]);
    }
    found.relative_overlap[c] = q.overlap / std::min(ri, rj);
  }
}

/// Zeroes the owner-ring slots p mod the ring's size of the pairs p of particles [begin, end),
/// which hold a lower pair's results (read by now), so that the pairs not in contact hold zeros
/// for the gather; a far pair's slot of its own keeps its zero.
template <bool with_rolling, bool conduct>
void clear_ring_run(const NeighborList& list, PairForces& out, std::size_t begin, std::size_t end) {
  const std::size_t from = list.first[begin] & (out.ring_size - 1);
  const std::size_t count = list.first[end] - list.first[begin];
  // At most two runs: up to the ring's end, and from its start.
  const std::size_t tail = std::min(count, out.ring_size - from);
  const auto clear = [&](auto& slots, auto zero) {
    std::fill_n(slots.begin() + from, tail, zero);
    std::fill_n(slots.begin(), count - tail, zero);
  };
  clear(out.force, Vec3{});
  clear(out.lever, Vec3{});
  if (with_rolling) clear(out.rolling, Vec3{});
  if (conduct) clear(out.heat, 0.0);
}

/// Stores the evaluated contacts for the partners' gather (history in the pair slots), and each
/// particle of the block sums its weight and its own contacts in list order (in its force, torque
/// and heat flow). Returns the largest relative overlap.
template <bool with_rolling, bool conduct, SlotOrder order>
double store_contacts(Particles& p, const BlockContacts& found, std::size_t begin, std::size_t end,
                      const Vec3& gravity, NeighborList& list, PairForces& out,
                      double worst_overlap) {
  for (std::size_t i = begin; i < end; ++i) {
    p.force[i] = gravity * p.mass[i];
    p.torque[i] = {};
    if (with_rolling) out.own_rolling[i] = {};
    if (conduct) p.heat_flow[i] = 0.0;
  }
  if constexpr (order == SlotOrder::owner_ring) {
    if (out.ring_size < list.shear.size())
      clear_ring_run<with_rolling, conduct>(list, out, begin, end);
  }
  // One flat loop over the contacts, adding into the owners' sums in memory: a loop per particle
  // would end in a mispredicted branch for most particles (their contact counts vary). Raw
  // pointers: through the vectors the compiler would reload every data pointer after each store.
  const std::uint32_t* pairs = found.pair.data();
  const std::uint32_t* slot_of = out.slot_of_pair<order>(list);
  const std::uint32_t* owners = list.owner.data();
  const Vec3* forces = found.force.data();
  const Vec3* levers = found.lever.data();
  Vec3* shear = list.shear.data();
  Vec3* slot_force = out.force.data();
  Vec3* slot_lever = out.lever.data();
  Vec3* force = p.force.data();
  Vec3* torque = p.torque.data();
  const std::uint32_t contacts = found.size();
  for (std::uint32_t c = 0; c < contacts; ++c) {
    const std::uint32_t pair = pairs[c];
    const std::uint32_t at = slot_of[pair];
    const std::uint32_t i = owners[pair];
    shear[pair] = found.shear[c];
    slot_force[at] = forces[c];
    slot_lever[at] = levers[c];
    force[i] += forces[c];
    torque[i] += levers[c];
    if (with_rolling) out.own_rolling[i] += out.rolling[at] = found.rolling[c];
    if (conduct) p.heat_flow[i] += out.heat[at] = found.heat[c];
    worst_overlap = std::max(worst_overlap, found.relative_overlap[c]);
  }
  return worst_overlap;
}

/// Particles per block of the pair kernel: enough contacts for a long evaluation loop, few enough
/// that the block's slots stay in the first-level cache until they are summed.
constexpr std::size_t kPairBlock = 64;

/// How far ahead of a block the pair kernel asks for the particles' data. A block's partners
/// are higher indices, up to a few thousand ahead in the spatial order, so most particles are
/// first read as a lower block's partner, in a gather the hardware does not foresee: on a bed
/// larger than the last-level cache each such read waited for memory (docs/performance.md).
constexpr std::size_t kPrefetchAhead = 4096;

/// Evaluates the own pairs of the particles [begin, end) (a block of at most kPairBlock), stores
/// them in the slot order `order` for the partners' gather and sums each particle's own
/// (store_contacts); returns the largest overlap relative to the smaller radius, of these and
/// `worst_overlap`. `found` is the calling thread's scratch. The particles ahead are asked for
/// up to `prefetch_end` only: in a team, the end of the block's share, beyond which the
/// particles are another thread's, which wrote them last (asking for them pulled thousands of
/// particles' lines from the other core's cache every step, docs/performance.md). `conductance` is
/// only read when `conduct`. A block reads the particles [begin, end) and their partners (higher
/// indices) and writes its own pairs' slots and the particles' own sums: blocks on different
/// threads may run at once, and the results do not depend on which thread runs which.
template <class Model, bool conduct, SlotOrder order>
double evaluate_pair_block(Particles& p, const ContactTable& table, double dt, NeighborList& list,
                           PairForces& out, ConductanceModel conductance, const Vec3& gravity,
                           BlockContacts& found, std::size_t begin, std::size_t end,
                           std::size_t prefetch_end, double worst_overlap) {
  constexpr bool with_rolling = Model::has_rolling;
  // The partners' data of a block kPrefetchAhead ahead, asked for a few arrays before each of
  // the block's phases: about a hundred requests at once overran the core's miss buffers (the
  // 1.46 M-particle bed ran 14 % slower with them all before the first phase).
  const std::size_t ahead = std::min(begin + kPrefetchAhead, prefetch_end);
  const std::size_t ahead_end = std::min(end + kPrefetchAhead, prefetch_end);
  const auto prefetch = [&](const auto& values) {  // one request per cache line
    if (ahead >= ahead_end) return;
    const char* from = reinterpret_cast<const char*>(values.data() + ahead);
    const char* to = reinterpret_cast<const char*>(values.data() + ahead_end);
    for (; from < to; from += 64) __builtin_prefetch(from, 0, 1);
  };
  prefetch(p.position);
  prefetch(p.radius);
  found.collect<with_rolling, conduct, order>(p, list, out, begin, end);
  prefetch(p.velocity);
  prefetch(p.angular_velocity);
  evaluate_contacts<Model, conduct>(p, table, dt, list, conductance, found);
  prefetch(p.mass);
  prefetch(p.material);
  if (conduct) prefetch(p.temperature);
  return store_contacts<with_rolling, conduct, order>(p, found, begin, end, gravity, list, out,
                                                      worst_overlap);
}

/// Evaluates every pair of the half list in blocks of particles, as `blocks` hands them out (reset
/// for p.size() particles in blocks of kPairBlock), in the slot order `order` (which
/// PairForces::arrange has put `out` in); returns the
/// largest overlap relative to the smaller radius among the blocks the calling thread ran. Called
/// by every thread of a team, which meet at a barrier at the end, or by one thread alone.
template <class Model, bool conduct, SlotOrder order>
double evaluate_pairs(Particles& p, const ContactTable& table, double dt, NeighborList& list,
                      PairForces& out, ConductanceModel conductance, const Vec3& gravity,
                      BlockQueue& blocks) {
  double worst_overlap = 0.0;
  BlockContacts found;
  blocks.run([&](std::size_t begin, std::size_t end) {
    worst_overlap = evaluate_pair_block<Model, conduct, order>(
        p, table, dt, list, out, conductance, gravity, found, begin, end, blocks.share_end(begin),
        worst_overlap);
  });
#pragma omp barrier
  return worst_overlap;
}

/// Each particle of [begin, end) sets its force to its own sum (left in it by
/// evaluate_pair_block) minus the forces of the pairs where it is the partner (in a fixed order:
/// ascending by owner), its torque likewise and, with conduction, its heat flow, from the slots
/// in the order `order`. Once the pair blocks of every particle up to `end` are done (the slots of
/// a particle may have been written by any thread); any thread may gather any range.
template <bool with_rolling, bool conduct, SlotOrder order>
void gather_pairs(Particles& p, const NeighborList& list, const PairForces& in, std::size_t begin,
                  std::size_t end) {
  for (std::size_t k = begin; k < end; ++k) {
    Vec3 force = p.force[k];
    Vec3 lever = p.torque[k];
    Vec3 rolling = with_rolling ? in.own_rolling[k] : Vec3{};
    double heat = conduct ? p.heat_flow[k] : 0.0;
    for (std::uint32_t at = list.as_partner_first[k]; at < list.as_partner_first[k + 1]; ++at) {
      const std::uint32_t s = order == SlotOrder::owner_ring ? in.ring_slot_as_partner[at] : at;
      force -= in.force[s];
      lever += in.lever[s];
      if (with_rolling) rolling -= in.rolling[s];
      if (conduct) heat -= in.heat[s];
    }
    p.force[k] = force;
    p.torque[k] = lever * (-p.radius[k]) + rolling;
    if (conduct) p.heat_flow[k] = heat;
  }
}

}  // namespace dmls::engine
