#pragma once
// The order particles are stored in, for cache locality: sorted along a Z-order (Morton) curve
// over cells of the neighbour search's size, so that particles close in space are close in
// memory in every direction, and a pair's two particles are mostly in cache together.

#include <cstddef>
#include <vector>

#include "engine/vec3.hpp"

namespace dmls::engine {

/// The indices of `positions` in Z-order of cells of `cell_size` (> 0); equal keys keep their
/// order (a stable sort), so the order is the same for any thread count.
std::vector<std::size_t> z_order(const std::vector<Vec3>& positions, double cell_size);

}  // namespace dmls::engine
