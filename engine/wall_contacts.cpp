#include "wall_contacts.hpp"

#include <algorithm>
#include <numeric>

namespace dmls::engine {

WallContacts::WallContacts(std::size_t candidates, int slots)
    : slots_(static_cast<std::size_t>(slots)),
      previous_feature_(candidates * slots_, 0),
      current_feature_(candidates * slots_, 0),
      previous_shear_(candidates * slots_),
      current_shear_(candidates * slots_),
      previous_count_(candidates, 0),
      current_count_(candidates, 0) {}

void WallContacts::finish_step() {
  previous_feature_.swap(current_feature_);
  previous_shear_.swap(current_shear_);
  previous_count_.swap(current_count_);
  std::fill(current_count_.begin(), current_count_.end(), std::uint8_t{0});
}

WallContacts WallContacts::carried(const std::vector<std::uint32_t>& old_candidates,
                                   const std::vector<std::uint32_t>& new_candidates,
                                   const std::vector<std::int64_t>& new_of_old, int slots) const {
  WallContacts next(new_candidates.size(), slots);
  for (std::size_t old = 0; old < previous_count_.size(); ++old) {
    if (previous_count_[old] == 0) continue;
    const std::uint32_t particle = old_candidates[old];
    const std::int64_t moved = particle < new_of_old.size() ? new_of_old[particle] : -1;
    if (moved < 0) continue;
    const auto at =
        std::lower_bound(new_candidates.begin(), new_candidates.end(), std::uint32_t(moved));
    if (at == new_candidates.end() || *at != moved) continue;
    const auto c = static_cast<std::size_t>(at - new_candidates.begin());
    const std::size_t count = std::min<std::size_t>(previous_count_[old], next.slots_);
    for (std::size_t s = 0; s < count; ++s) {
      next.current_feature_[c * next.slots_ + s] = previous_feature_[old * slots_ + s];
      next.current_shear_[c * next.slots_ + s] = previous_shear_[old * slots_ + s];
    }
    next.current_count_[c] = static_cast<std::uint8_t>(count);
  }
  next.finish_step();
  return next;
}

std::size_t WallContacts::active() const {
  return std::accumulate(previous_count_.begin(), previous_count_.end(), std::size_t{0});
}

}  // namespace dmls::engine
