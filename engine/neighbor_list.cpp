#include "neighbor_list.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "engine/cell_grid.hpp"
#include "engine/parallel.hpp"
#include "engine/slot_map.hpp"

namespace dmls::engine {

NeighborList::NeighborList(double skin, double near_skin)
    : skin_(skin), near_skin_(std::min(near_skin, skin)) {}

void NeighborList::build(const Particles& particles,
                         const std::vector<std::int64_t>& previous_slot) {
  if (particles.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("too many particles for 32-bit neighbour indices");
  }
  find_candidates(particles);
  built_positions_ = particles.position;
  ++builds_;
  select_near(particles, previous_slot);
}

void NeighborList::drop(const Particles& particles, const std::vector<std::int64_t>& kept) {
  const std::size_t before = built_positions_.size();
  const std::size_t n = kept.size();
  if (particles.size() != n || candidate_first_.size() != before + 1) {
    throw std::logic_error("NeighborList::drop: the kept particles do not match the lists");
  }
  std::vector<std::int64_t> new_of_old = new_index_of_old(kept, 0);
  new_of_old.resize(before, -1);
  std::vector<std::uint32_t> first(n + 1, 0);
  std::vector<std::uint32_t> partners;
  partners.reserve(candidate_partner_.size());
  std::vector<Vec3> built(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto old = static_cast<std::size_t>(kept[i]);
    // Removal keeps the order, so the renumbered partners stay ascending.
    for (std::uint32_t c = candidate_first_[old]; c < candidate_first_[old + 1]; ++c) {
      const std::int64_t j = new_of_old[candidate_partner_[c]];
      if (j >= 0) partners.push_back(static_cast<std::uint32_t>(j));
    }
    first[i + 1] = static_cast<std::uint32_t>(partners.size());
    built[i] = built_positions_[old];
  }
  candidate_first_ = std::move(first);
  candidate_partner_ = std::move(partners);
  built_positions_ = std::move(built);
  select_near(particles, kept);
}

void NeighborList::select_near(const Particles& particles,
                               const std::vector<std::int64_t>& previous_slot) {
  if (candidate_first_.size() != particles.size() + 1) {
    throw std::logic_error(
        "near list selected for other particles than the candidates were built for");
  }
  std::vector<std::uint32_t> old_first;
  std::vector<std::uint32_t> old_partner;
  std::vector<Vec3> old_shear;
  old_first.swap(first);
  old_partner.swap(partner);
  old_shear.swap(shear);

  const auto& x = particles.position;
  const auto& r = particles.radius;
  const auto near = [&](std::uint32_t i, std::uint32_t j) {
    const double reach = r[i] + r[j] + near_skin_;
    return norm2(x[i] - x[j]) < reach * reach;
  };
  const std::size_t n = particles.size();
  first.assign(n + 1, 0);
  const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) if (count >= kMinParallelLoop)
  for (std::int64_t i = 0; i < count; ++i) {
    std::uint32_t found = 0;
    for (std::uint32_t c = candidate_first_[i]; c < candidate_first_[i + 1]; ++c) {
      found += near(static_cast<std::uint32_t>(i), candidate_partner_[c]) ? 1 : 0;
    }
    first[i + 1] = found;
  }
  for (std::size_t i = 0; i < n; ++i) first[i + 1] += first[i];
  partner.resize(first[n]);
  owner.resize(first[n]);
#pragma omp parallel for schedule(static) if (count >= kMinParallelLoop)
  for (std::int64_t i = 0; i < count; ++i) {
    std::uint32_t slot = first[i];
    for (std::uint32_t c = candidate_first_[i]; c < candidate_first_[i + 1]; ++c) {
      const std::uint32_t j = candidate_partner_[c];
      if (!near(static_cast<std::uint32_t>(i), j)) continue;
      owner[slot] = static_cast<std::uint32_t>(i);
      partner[slot++] = j;
    }
  }
  index_partners(n);
  shear.assign(partner.size(), Vec3{});
  if (!old_first.empty()) carry_history(old_first, old_partner, old_shear, previous_slot);
  selected_positions_ = particles.position;
  ++selections_;
}

void NeighborList::carry_history(const std::vector<std::uint32_t>& old_first,
                                 const std::vector<std::uint32_t>& old_partner,
                                 const std::vector<Vec3>& old_shear,
                                 const std::vector<std::int64_t>& previous_slot) {
  // Each new pair looks itself up in the old list by the particles' old slots.
  const auto old_count = static_cast<std::int64_t>(old_first.size() - 1);
  const auto old_index = [&](std::size_t i) -> std::int64_t {
    const std::int64_t slot =
        previous_slot.empty() ? static_cast<std::int64_t>(i) : previous_slot[i];
    return slot < old_count ? slot : -1;
  };
  const auto count = static_cast<std::int64_t>(first.size() - 1);
#pragma omp parallel for schedule(static) if (count >= kMinParallelLoop)
  for (std::int64_t i = 0; i < count; ++i) {
    const std::int64_t oi = old_index(static_cast<std::size_t>(i));
    if (oi < 0) continue;
    for (std::uint32_t p = first[i]; p < first[i + 1]; ++p) {
      const std::int64_t oj = old_index(partner[p]);
      if (oj < 0) continue;
      const auto low = static_cast<std::size_t>(std::min(oi, oj));
      const auto high = static_cast<std::uint32_t>(std::max(oi, oj));
      const auto begin = old_partner.begin() + old_first[low];
      const auto end = old_partner.begin() + old_first[low + 1];
      const auto found = std::lower_bound(begin, end, high);
      if (found == end || *found != high) continue;
      const Vec3& history = old_shear[static_cast<std::size_t>(found - old_partner.begin())];
      shear[p] = oi < oj ? history : -history;  // stored from the lower slot's side
    }
  }
}

void NeighborList::find_candidates(const Particles& particles) {
  const std::size_t n = particles.size();
  double max_radius = 0.0;
  for (const double r : particles.radius) max_radius = std::max(max_radius, r);
  const CellGrid grid(particles.position, std::max(2.0 * max_radius + skin_, 1e-300));
  const auto& x = particles.position;
  const auto& r = particles.radius;
  const auto for_each_partner = [&](std::uint32_t i, auto&& visit) {
    grid.for_each_near(grid.cell_of(x[i]), [&](std::uint32_t j) {
      if (j <= i) return;
      const double reach = r[i] + r[j] + skin_;
      if (norm2(x[i] - x[j]) < reach * reach) visit(j);
    });
  };

  // Two passes (count, then fill) keep the build free of per-particle allocations.
  std::vector<std::uint32_t>& row = candidate_first_;
  std::vector<std::uint32_t>& partners = candidate_partner_;
  row.assign(n + 1, 0);
  const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) if (count >= kMinParallelLoop)
  for (std::int64_t i = 0; i < count; ++i) {
    std::uint32_t found = 0;
    for_each_partner(static_cast<std::uint32_t>(i), [&](std::uint32_t) { ++found; });
    row[i + 1] = found;
  }
  for (std::size_t i = 0; i < n; ++i) row[i + 1] += row[i];
  partners.resize(row[n]);
#pragma omp parallel for schedule(static) if (count >= kMinParallelLoop)
  for (std::int64_t i = 0; i < count; ++i) {
    std::uint32_t slot = row[i];
    for_each_partner(static_cast<std::uint32_t>(i), [&](std::uint32_t j) { partners[slot++] = j; });
    std::sort(partners.begin() + row[i], partners.begin() + row[i + 1]);
  }
}

void NeighborList::index_partners(std::size_t count) {
  as_partner_first.assign(count + 1, 0);
  for (const std::uint32_t j : partner) ++as_partner_first[j + 1];
  for (std::size_t k = 0; k < count; ++k) as_partner_first[k + 1] += as_partner_first[k];
  partner_position.resize(partner.size());
  as_partner_pair.resize(partner.size());
  std::vector<std::uint32_t> fill(as_partner_first.begin(), as_partner_first.end() - 1);
  for (std::uint32_t p = 0; p < partner.size(); ++p) {
    partner_position[p] = fill[partner[p]]++;
    as_partner_pair[partner_position[p]] = p;
  }
}

}  // namespace dmls::engine
