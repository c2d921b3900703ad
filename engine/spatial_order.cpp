#include "spatial_order.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>

#include "engine/cell_grid.hpp"

namespace dmls::engine {

namespace {

/// Interleaves the bits of three 21-bit cell coordinates: cells close in space get close keys
/// in every direction (a Z-order curve), unlike a row-major cell index.
std::uint64_t morton_key(const std::array<int, 3>& cell) {
  const auto spread = [](std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  return spread(static_cast<std::uint64_t>(cell[0])) |
         spread(static_cast<std::uint64_t>(cell[1])) << 1 |
         spread(static_cast<std::uint64_t>(cell[2])) << 2;
}

}  // namespace

std::vector<std::size_t> z_order(const std::vector<Vec3>& positions, double cell_size) {
  const CellGrid grid(positions, cell_size);
  std::vector<std::uint64_t> keys(positions.size());
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = morton_key(grid.cell_of(positions[i]));
  std::vector<std::size_t> order(positions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  return order;
}

}  // namespace dmls::engine
