#include "wall_contacts.hpp"

#include <algorithm>

namespace dmls::engine {

void WallContacts::resize(std::size_t particles) {
  const std::size_t slots = particles * kSlots;
  previous_key_.assign(slots, 0);
  current_key_.assign(slots, 0);
  previous_shear_.assign(slots, Vec3{});
  current_shear_.assign(slots, Vec3{});
  previous_count_.assign(particles, 0);
  current_count_.assign(particles, 0);
}

void WallContacts::finish_step() {
  previous_key_.swap(current_key_);
  previous_shear_.swap(current_shear_);
  previous_count_.swap(current_count_);
  std::fill(current_count_.begin(), current_count_.end(), std::uint8_t{0});
}

void WallContacts::remap(const std::vector<std::int64_t>& previous_slot) {
  const std::size_t n = previous_slot.size();
  std::vector<std::uint64_t> keys(n * kSlots, 0);
  std::vector<Vec3> shears(n * kSlots);
  std::vector<std::uint8_t> counts(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (previous_slot[i] < 0) continue;
    const auto old = static_cast<std::size_t>(previous_slot[i]);
    counts[i] = previous_count_[old];
    std::copy_n(previous_key_.begin() + old * kSlots, kSlots, keys.begin() + i * kSlots);
    std::copy_n(previous_shear_.begin() + old * kSlots, kSlots, shears.begin() + i * kSlots);
  }
  previous_key_.swap(keys);
  previous_shear_.swap(shears);
  previous_count_.swap(counts);
  current_key_.assign(n * kSlots, 0);
  current_shear_.assign(n * kSlots, Vec3{});
  current_count_.assign(n, 0);
}

}  // namespace dmls::engine
