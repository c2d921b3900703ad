// Tests of read_stl (engine/walls/stl_reader.hpp) on ASCII and binary files written here, byte by
// byte, independently of the reader.

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/walls/stl_reader.hpp"
#include "walls/mesh_shapes.hpp"

namespace {

using dmls::engine::read_stl;
using dmls::engine::TriangleMesh;
using dmls::engine::Vec3;
namespace fs = std::filesystem;
namespace shapes = dmls::engine::test;

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "dmls_walls_stl";
  fs::create_directories(dir);
  return dir / name;
}

fs::path write_file(const std::string& name, const std::string& bytes) {
  const fs::path path = temp_file(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string ascii_stl(const std::vector<Vec3>& corners) {
  std::string text = "solid test part\n";
  for (std::size_t i = 0; i < corners.size(); i += 3) {
    text += "  facet normal 0 0 0\n    outer loop\n";
    for (std::size_t k = i; k < i + 3; ++k)
      text += "      vertex " + std::to_string(corners[k].x) + " " + std::to_string(corners[k].y) +
              " " + std::to_string(corners[k].z) + "\n";
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid test part\n";
}

void append_u32(std::string& bytes, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes += static_cast<char>(v >> (8 * i) & 0xff);
}

std::string binary_stl(const std::vector<Vec3>& corners, const std::string& header) {
  std::string bytes = header;
  bytes.resize(80, ' ');
  append_u32(bytes, static_cast<std::uint32_t>(corners.size() / 3));
  const auto append_float = [&](double x) {
    append_u32(bytes, std::bit_cast<std::uint32_t>(static_cast<float>(x)));
  };
  for (std::size_t i = 0; i < corners.size(); i += 3) {
    for (int k = 0; k < 3; ++k) append_float(0);  // normal
    for (std::size_t k = i; k < i + 3; ++k) {
      append_float(corners[k].x);
      append_float(corners[k].y);
      append_float(corners[k].z);
    }
    bytes += std::string(2, '\0');  // attribute byte count
  }
  return bytes;
}

// Not symmetric, so a reader that mixed up corners or axes would not pass.
std::vector<Vec3> part() {
  auto corners = shapes::two_triangle_square();
  for (Vec3& c : corners) c = Vec3{2 * c.x + 0.5, 3 * c.y - 1, c.x + c.y};
  return corners;
}

void expect_mesh_of(const TriangleMesh& mesh, const std::vector<Vec3>& corners) {
  ASSERT_EQ(mesh.triangle_count(), corners.size() / 3);
  EXPECT_EQ(mesh.vertex_count(), 4u);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh.vertices()[mesh.triangle(t)[k]], corners[3 * t + k]);
}

TEST(WallStl, AsciiRoundTrip) {
  const fs::path path = write_file("ascii.stl", ascii_stl(part()));
  const TriangleMesh mesh = read_stl(path);
  expect_mesh_of(mesh, part());
  EXPECT_EQ(mesh.name(), path.string());
}

TEST(WallStl, AsciiNumbersMayHaveAPlusSign) {
  std::string ascii = ascii_stl(part());
  for (std::size_t at = ascii.find(" 2.5"); at != std::string::npos;
       at = ascii.find(" 2.5", at + 2))
    ascii.replace(at, 1, " +");
  ASSERT_NE(ascii.find("+2.5"), std::string::npos);
  expect_mesh_of(read_stl(write_file("plus.stl", ascii)), part());
}

TEST(WallStl, BinaryRoundTrip) {
  expect_mesh_of(read_stl(write_file("binary.stl", binary_stl(part(), "exported by a test"))),
                 part());
}

TEST(WallStl, BinaryWhoseHeaderStartsWithSolidIsReadAsBinary) {
  expect_mesh_of(read_stl(write_file("solid_header.stl", binary_stl(part(), "solid part"))),
                 part());
}

TEST(WallStl, AsciiWithSeveralSolids) {
  const auto corners = part();
  const std::vector<Vec3> first(corners.begin(), corners.begin() + 3);
  const std::vector<Vec3> second(corners.begin() + 3, corners.end());
  expect_mesh_of(read_stl(write_file("two_solids.stl", ascii_stl(first) + ascii_stl(second))),
                 corners);
}

void expect_failure(const fs::path& path, const std::string& needle) {
  try {
    (void)read_stl(path);
    ADD_FAILURE() << path << " was read, expected an error with: " << needle;
  } catch (const std::exception& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
  }
}

TEST(WallStl, EmptyFilesAreRejected) {
  expect_failure(write_file("empty_ascii.stl", "solid nothing\nendsolid nothing\n"),
                 "no triangles");
  expect_failure(write_file("empty_binary.stl", binary_stl({}, "no facets")), "no triangles");
  expect_failure(write_file("zero_bytes.stl", ""), "too short");
}

TEST(WallStl, TruncatedFilesAreRejected) {
  const std::string binary = binary_stl(part(), "exported");
  expect_failure(write_file("cut_binary.stl", binary.substr(0, binary.size() - 10)), "truncated");
  const std::string solid = binary_stl(part(), "solid part");
  expect_failure(write_file("cut_solid_binary.stl", solid.substr(0, solid.size() - 10)),
                 "not text");
  const std::string ascii = ascii_stl(part());
  expect_failure(write_file("cut_ascii.stl", ascii.substr(0, ascii.find("endloop"))), "truncated");
  expect_failure(write_file("no_endsolid.stl", ascii.substr(0, ascii.find("endsolid"))),
                 "truncated");
}

TEST(WallStl, MalformedAsciiIsRejectedWithTheLine) {
  std::string ascii = ascii_stl(part());
  const std::size_t at = ascii.find("vertex", ascii.find("vertex") + 1);
  ascii.replace(at, 6, "vertex x");
  expect_failure(write_file("bad_number.stl", ascii), "line 5: expected a number, got 'x'");
  expect_failure(write_file("bad_keyword.stl", "solid a\n facet normal 0 0 0\n inner loop\n"),
                 "line 3: expected 'outer', got 'inner'");
}

TEST(WallStl, InvalidMeshesAreRejectedWithTheFileName) {
  const std::vector<Vec3> three_on_an_edge{{0, 0, 0},  {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {1, 0, 0},
                                           {0, -1, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  expect_failure(write_file("non_manifold.stl", ascii_stl(three_on_an_edge)), "non-manifold");
  expect_failure(write_file("degenerate.stl", binary_stl({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, "")),
                 "degenerate");
}

TEST(WallStl, MissingFileIsRejected) {
  expect_failure(temp_file("does_not_exist.stl"), "cannot be opened");
}

}  // namespace
