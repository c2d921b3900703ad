#pragma once
// Where a field sampled on a grid crosses zero, as line segments (marching squares).
//
// The surrogate maps draw the boundary of the region the optimisation's constraints allow: the
// zero line of their margin on the map's grid. gnuplot can trace contours, but only at the levels
// of the whole plot, and it writes them in a format the map's CSV reader cannot read back; the
// segments are computed here instead and drawn as a line.

#include <array>
#include <vector>

namespace dmls::reports {

/// A segment from (x0, y0) to (x1, y1).
using Segment = std::array<double, 4>;

/// The segments of value = 0 over the grid x[i] × y[j], `values` indexed [i * y.size() + j]
/// (x in the outer loop, as the map's tables are written). Crossings are interpolated linearly
/// along the cell edges; a cell whose corners alternate in sign (a saddle) gives two segments
/// that keep the cell's centre on the side of its mean. Zero counts as inside (>= 0).
std::vector<Segment> zero_contour(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& values);

}  // namespace dmls::reports
