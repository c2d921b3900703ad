#pragma once
// The inverse of a slot map: after particles were removed, reordered or added, each old index's
// new one.

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace dmls::engine {

/// Each old index's new index (-1: gone) from `slots`, each new index's old one (-1: a new
/// particle); empty `slots` means the `count` indices are unchanged. The map ends at the largest
/// old index kept: an old index beyond its end is gone too.
inline std::vector<std::int64_t> new_index_of_old(const std::vector<std::int64_t>& slots,
                                                  std::size_t count) {
  std::vector<std::int64_t> map(slots.empty() ? count : 0);
  std::iota(map.begin(), map.end(), std::int64_t{0});
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (slots[i] < 0) continue;
    const auto old = static_cast<std::size_t>(slots[i]);
    if (old >= map.size()) map.resize(old + 1, -1);
    map[old] = static_cast<std::int64_t>(i);
  }
  return map;
}

}  // namespace dmls::engine
