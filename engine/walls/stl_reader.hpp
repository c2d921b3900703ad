#pragma once
// Reading STL files into mesh walls.

#include <filesystem>

#include "engine/walls/triangle_mesh.hpp"

namespace dmls::engine {

/// Reads an ASCII or binary STL file into a TriangleMesh named after the file. The format is
/// told by size, not by the first word: a file of exactly 84 + 50 n bytes, n being the triangle
/// count at byte 80, is binary even if its header starts with "solid" (many exporters write
/// that); otherwise it must be ASCII. Facet normals are ignored (the mesh is two-sided and
/// exporters often write them wrong). Throws std::runtime_error naming the file when it cannot be
/// read or is malformed or truncated, and the mesh's std::invalid_argument when its triangles do
/// not make a valid mesh (none, degenerate, non-manifold). STL carries no unit: every coordinate
/// is multiplied by `length_unit`, the length of one of the file's units in metres (1e-3 for a
/// file in millimetres, as most CAD exports are).
TriangleMesh read_stl(const std::filesystem::path& path, double length_unit = 1.0);

}  // namespace dmls::engine
