#pragma once
// The tangential history of one wall's contacts.
//
// The history is kept per candidate of the wall (the particles within reach of it when the lists
// were built, in the order of the candidate list), with room for as many contacts as the geometry
// reports at once (a plane's candidates need one slot, a mesh's up to WallTouches::kCapacity),
// keyed by the touched feature. The kernel reads the previous step's history of a candidate and
// writes this step's into a second buffer at the same place (a contact that did not recur has
// ended); the buffers are swapped after the step. Compact and in candidate order, so the kernel
// reads it as it walks the candidates; a history per particle with slots for all walls took a
// cache miss per candidate, most of the wall kernel's time. When the candidate lists are rebuilt
// the history follows its particles into the new list.

#include <cstdint>
#include <vector>

#include "engine/vec3.hpp"

namespace dmls::engine {

class WallContacts {
 public:
  WallContacts() = default;
  /// An empty history for `candidates` candidates with `slots` contacts each.
  WallContacts(std::size_t candidates, int slots);

  /// The shear of the previous step's contact of candidate c with `feature`, or zero. Inline: the
  /// wall kernel calls it for every touch.
  Vec3 previous(std::size_t c, std::uint32_t feature) const {
    const std::size_t base = c * slots_;
    for (std::size_t s = 0; s < previous_count_[c]; ++s) {
      if (previous_feature_[base + s] == feature) return previous_shear_[base + s];
    }
    return {};
  }
  /// Records this step's contact of candidate c; false when all its slots are used (the
  /// geometry reported more touches than it declares).
  bool record(std::size_t c, std::uint32_t feature, const Vec3& shear) {
    if (current_count_[c] == slots_) return false;
    const std::size_t slot = c * slots_ + current_count_[c]++;
    current_feature_[slot] = feature;
    current_shear_[slot] = shear;
    return true;
  }
  /// Makes this step's contacts the previous ones and starts an empty step.
  void finish_step();
  /// This history for a new candidate list of the wall, with `slots` contacts per candidate.
  /// `new_of_old` maps the particle indices of `old_candidates` to those of `new_candidates` (-1
  /// or beyond its end: gone). A contact whose particle is no longer a candidate has ended.
  WallContacts carried(const std::vector<std::uint32_t>& old_candidates,
                       const std::vector<std::uint32_t>& new_candidates,
                       const std::vector<std::int64_t>& new_of_old, int slots) const;

  /// The contacts of the previous step.
  std::size_t active() const;
  /// Contacts each candidate has room for.
  int slots() const { return static_cast<int>(slots_); }

 private:
  std::size_t slots_ = 0;
  std::vector<std::uint32_t> previous_feature_, current_feature_;
  std::vector<Vec3> previous_shear_, current_shear_;
  std::vector<std::uint8_t> previous_count_, current_count_;
};

}  // namespace dmls::engine
