#pragma once
// The tangential history of particle-wall contacts.
//
// Each particle keeps up to kSlots contacts with wall features, keyed by (wall, feature). The
// kernel reads the history of the previous step and writes that of this step into a second
// buffer (a contact that did not recur has ended); the buffers are swapped after all walls.
// The arrays follow the particles when they are reordered or removed.

#include <cstdint>
#include <vector>

#include "engine/vec3.hpp"

namespace dmls::engine {

class WallContacts {
 public:
  static constexpr int kSlots = 8;

  /// Key of a contact with `feature` of wall number `wall`.
  static std::uint64_t key(std::size_t wall, std::uint32_t feature) {
    return (static_cast<std::uint64_t>(wall) << 32) | feature;
  }

  void resize(std::size_t particles);
  /// The shear of the previous step's contact `contact_key` of particle i, or zero. Inline: the
  /// wall kernel calls it for every touch.
  Vec3 previous(std::size_t i, std::uint64_t contact_key) const {
    const std::size_t base = i * kSlots;
    for (std::size_t s = 0; s < previous_count_[i]; ++s) {
      if (previous_key_[base + s] == contact_key) return previous_shear_[base + s];
    }
    return {};
  }
  /// Records this step's contact of particle i; false when all slots are used.
  bool record(std::size_t i, std::uint64_t contact_key, const Vec3& shear) {
    if (current_count_[i] == kSlots) return false;
    const std::size_t slot = i * kSlots + current_count_[i]++;
    current_key_[slot] = contact_key;
    current_shear_[slot] = shear;
    return true;
  }
  /// Makes this step's contacts the previous ones and starts an empty step.
  void finish_step();
  /// Keeps particle slots as `previous_slot` says (new index -> old index, -1: new particle).
  void remap(const std::vector<std::int64_t>& previous_slot);

  std::size_t active(std::size_t i) const { return previous_count_[i]; }

 private:
  std::vector<std::uint64_t> previous_key_, current_key_;
  std::vector<Vec3> previous_shear_, current_shear_;
  std::vector<std::uint8_t> previous_count_, current_count_;
};

}  // namespace dmls::engine
