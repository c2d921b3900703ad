#include "wall_candidates.hpp"

#include "engine/parallel.hpp"
#include "engine/slot_map.hpp"
#include "engine/walls/wall_touch.hpp"

namespace dmls::engine {

void WallCandidates::find(const std::vector<Wall>& walls, const Particles& p, double time,
                          double reach, const std::vector<std::int64_t>& slots) {
  const std::vector<std::vector<std::uint32_t>> old_candidates = std::move(candidates_);
  candidates_.assign(walls.size(), {});
  offsets_at_find_.assign(walls.size(), Vec3{});
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    const Vec3 offset = wall.translation(time);
    offsets_at_find_[w] = offset;
    std::vector<std::uint8_t> near(p.size(), 0);
    visit_geometry(wall, [&](const auto& geometry) {
      const auto count = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static) if (count >= kMinParallelLoop)
      for (std::int64_t i = 0; i < count; ++i) {
        WallTouches touches;
        geometry.touch(p.position[i] - offset, p.radius[i] + reach, touches);
        near[i] = touches.count > 0 ? 1 : 0;
      }
    });
    for (std::size_t i = 0; i < near.size(); ++i) {
      if (near[i]) candidates_[w].push_back(static_cast<std::uint32_t>(i));
    }
  }
  carry_history(walls, old_candidates, new_index_of_old(slots, p.size()));
}

void WallCandidates::drop(const std::vector<std::int64_t>& kept) {
  const std::vector<std::int64_t> renumbered = new_index_of_old(kept, 0);
  std::vector<std::vector<std::uint32_t>> old_candidates = candidates_;
  for (std::vector<std::uint32_t>& list : candidates_) {
    std::vector<std::uint32_t> left;
    for (const std::uint32_t i : list) {
      if (i < renumbered.size() && renumbered[i] >= 0) {
        left.push_back(static_cast<std::uint32_t>(renumbered[i]));
      }
    }
    list = std::move(left);
  }
  // A drop keeps the walls' kinds, and with them their slots per candidate.
  for (std::size_t w = 0; w < history_.size(); ++w) {
    history_[w] =
        history_[w].carried(old_candidates[w], candidates_[w], renumbered, history_[w].slots());
  }
}

void WallCandidates::carry_history(const std::vector<Wall>& walls,
                                   const std::vector<std::vector<std::uint32_t>>& old_candidates,
                                   const std::vector<std::int64_t>& new_of_old) {
  history_.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const int touches = visit_geometry(walls[w], [](const auto& geometry) {
      return std::decay_t<decltype(geometry)>::kMaxTouches;
    });
    const std::vector<std::uint32_t> none;
    history_[w] = history_[w].carried(w < old_candidates.size() ? old_candidates[w] : none,
                                      candidates_[w], new_of_old, touches);
  }
}

bool WallCandidates::moved_half_skin(const std::vector<Wall>& walls, double time,
                                     double skin) const {
  const double limit = 0.25 * skin * skin;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    if (norm2(walls[w].translation(time) - offsets_at_find_[w]) > limit) return true;
  }
  return false;
}

void WallCandidates::finish_step() {
  for (WallContacts& h : history_) h.finish_step();
}

std::size_t WallCandidates::active_contacts() const {
  std::size_t count = 0;
  for (const WallContacts& h : history_) count += h.active();
  return count;
}

}  // namespace dmls::engine
