#include "neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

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
  if (particles.size() != n || candidate_first_.size() != before + 1 ||
      first.size() != before + 1) {
    throw std::logic_error("NeighborList::drop: the kept particles do not match the lists");
  }
  std::vector<std::int64_t> new_of_old = new_index_of_old(kept, 0);
  new_of_old.resize(before, -1);
  // Removal keeps the order, so each kept row's renumbered partners stay ascending, and its
  // pairs keep their places relative to each other.
  const auto renumber_rows = [&](std::vector<std::uint32_t>& row_first,
                                 std::vector<std::uint32_t>& partners, auto&& keep_entry) {
    std::vector<std::uint32_t> kept_first(n + 1, 0);
    std::size_t to = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto old = static_cast<std::size_t>(kept[i]);
      for (std::uint32_t c = row_first[old]; c < row_first[old + 1]; ++c) {
        const std::int64_t j = new_of_old[partners[c]];
        if (j < 0) continue;
        keep_entry(to, c, i);
        partners[to++] = static_cast<std::uint32_t>(j);
      }
      kept_first[i + 1] = static_cast<std::uint32_t>(to);
    }
    partners.resize(to);
    row_first = std::move(kept_first);
  };
  renumber_rows(candidate_first_, candidate_partner_,
                [](std::size_t, std::uint32_t, std::size_t) {});
  renumber_rows(first, partner, [&](std::size_t to, std::uint32_t from, std::size_t i) {
    shear[to] = shear[from];
    owner[to] = static_cast<std::uint32_t>(i);
  });
  shear.resize(partner.size());
  owner.resize(partner.size());
  index_partners(n);
  const auto keep_positions = [&](std::vector<Vec3>& positions) {
    for (std::size_t i = 0; i < n; ++i) positions[i] = positions[static_cast<std::size_t>(kept[i])];
    positions.resize(n);
  };
  keep_positions(built_positions_);
  keep_positions(selected_positions_);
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
  const auto count = static_cast<std::int64_t>(n);
  const bool parallel = count >= kMinParallelLoop;
  // The points' centres and radii in the grid's order: the search reads each cell's run
  // contiguously, where through the particles' indices it would gather them from all over.
  const std::vector<std::uint32_t>& members = grid.members();
  member_position_.resize(n);
  member_radius_.resize(n);
#pragma omp parallel for schedule(static) if (parallel)
  for (std::int64_t k = 0; k < count; ++k) {
    member_position_[k] = x[members[k]];
    member_radius_[k] = r[members[k]];
  }

  // One search per particle: each thread keeps the partners of its share's rows, each row
  // ascending, and writes them at their place once every row's length is known.
  std::vector<std::uint32_t>& row = candidate_first_;
  std::vector<std::uint32_t>& partners = candidate_partner_;
  row.assign(n + 1, 0);
  thread_partners_.resize(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel if (parallel)
  {
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    const Share share = share_of(n, thread, static_cast<std::size_t>(omp_get_num_threads()));
    // The thread's own while it fills (the vectors' headers share cache lines, and every
    // append writes one); kept between builds for its capacity.
    std::vector<std::uint32_t> found = std::move(thread_partners_[thread]);
    found.clear();
    for (std::size_t i = share.begin; i < share.end; ++i) {
      const std::size_t start = found.size();
      grid.for_each_near_slot(grid.cell_of(x[i]), [&](std::uint32_t k) {
        const std::uint32_t j = members[k];
        if (j <= i) return;
        const double reach = r[i] + member_radius_[k] + skin_;
        if (norm2(x[i] - member_position_[k]) < reach * reach) found.push_back(j);
      });
      std::sort(found.begin() + static_cast<std::ptrdiff_t>(start), found.end());
      row[i + 1] = static_cast<std::uint32_t>(found.size() - start);
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) row[i + 1] += row[i];
      partners.resize(row[n]);
    }
    std::copy(found.begin(), found.end(),
              partners.begin() + static_cast<std::ptrdiff_t>(row[share.begin]));
    thread_partners_[thread] = std::move(found);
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
