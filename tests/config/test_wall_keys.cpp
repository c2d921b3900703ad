// [[wall]]: a mesh wall from an STL file reaches the engine in metres, and a file or a blade the
// process could not use is refused at its line.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include "campaign/plan/campaign_plan.hpp"
#include "config/config_support.hpp"
#include "simulation/process_config.hpp"

namespace dmls::config {
namespace {

using testing::parse;
using Point = std::array<double, 3>;

/// Writes an ASCII STL of the closed box [low, high] (in the file's own unit) into the temporary
/// folder and returns its path.
std::string box_stl(const std::string& name, const Point& low, const Point& high) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::ofstream out(path);
  out << "solid box\n";
  const auto corner = [&](int k) {  // bit 0: x, bit 1: y, bit 2: z at the high side
    return Point{(k & 1) ? high[0] : low[0], (k & 2) ? high[1] : low[1],
                 (k & 4) ? high[2] : low[2]};
  };
  const auto triangle = [&](int a, int b, int c) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (const int k : {a, b, c}) {
      const Point p = corner(k);
      out << "   vertex " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    }
    out << "  endloop\n endfacet\n";
  };
  for (const auto& [a, b, c, d] : {std::array<int, 4>{0, 2, 3, 1},
                                   {4, 5, 7, 6},
                                   {0, 1, 5, 4},
                                   {2, 6, 7, 3},
                                   {0, 4, 6, 2},
                                   {1, 3, 7, 5}}) {
    triangle(a, b, c);
    triangle(a, c, d);
  }
  out << "endsolid box\n";
  return path.string();
}

std::string wall_table(const std::string& file, const std::string& motion) {
  return "[bed]\nlength = \"0.6 mm\"\nwidth = \"0.6 mm\"\n\n[[wall]]\ntype = \"mesh\"\nfile = \"" +
         file + "\"\nlength_unit = \"1 mm\"\nmotion = \"" + motion + "\"\n";
}

/// The refusal process_setup gives `text`: its key, line and message.
Diagnostic refusal_of(const std::string& text) {
  try {
    simulation::process_setup(parse(text));
  } catch (const InputError& refused) {
    return refused.diagnostics().at(0);
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return {};
}

TEST(WallKeys, AMeshBladeReachesTheEngineInMetres) {
  // The straight blade's profile, 0.1 mm thick and 1 mm tall, across the bed and beyond.
  const std::string file = box_stl("dmls_blade_box.stl", {-0.1, -0.1, 0.0}, {0.0, 0.7, 1.0});
  const simulation::ProcessSetup setup =
      simulation::process_setup(parse(wall_table(file, "blade")));
  ASSERT_EQ(setup.spec.mesh_walls.size(), 1u);
  const engine::MeshWallSpec& wall = setup.spec.mesh_walls[0];
  EXPECT_EQ(wall.motion, engine::WallMotion::blade);
  EXPECT_EQ(wall.mesh.triangle_count(), 12u);
  double top = 0.0;
  for (const engine::Vec3& v : wall.mesh.vertices()) top = std::max(top, v.z);
  EXPECT_DOUBLE_EQ(top, 1e-3) << "1 mm in the file's unit";
  EXPECT_TRUE(parse("").entries("wall") == 0 &&
              simulation::process_setup(parse("")).spec.mesh_walls.empty());
}

TEST(WallKeys, AMissingOrBrokenFileIsRefusedAtItsLine) {
  const Diagnostic missing = refusal_of(wall_table("/nonexistent/blade.stl", "fixed"));
  EXPECT_EQ(missing.key, "wall[1].file");
  EXPECT_EQ(missing.where.line, 7);
  const std::filesystem::path broken = std::filesystem::temp_directory_path() / "dmls_broken.stl";
  std::ofstream(broken)
      << "solid nothing\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0\n";
  const Diagnostic malformed = refusal_of(wall_table(broken.string(), "fixed"));
  EXPECT_EQ(malformed.key, "wall[1].file");
  EXPECT_NE(malformed.message.find("dmls_broken.stl"), std::string::npos) << malformed.message;
}

TEST(WallKeys, ABladeThatWouldStartInThePowderOrMissASideIsRefusedAtItsLine) {
  const std::string ahead = box_stl("dmls_blade_ahead.stl", {-0.1, -0.1, 0.0}, {0.05, 0.7, 1.0});
  const Diagnostic a = refusal_of(wall_table(ahead, "blade"));
  EXPECT_EQ(a.key, "wall[1].file");
  EXPECT_EQ(a.where.line, 7);
  EXPECT_NE(a.message.find("its front is at x = 5e-05 m"), std::string::npos) << a.message;
  const std::string narrow = box_stl("dmls_blade_narrow.stl", {-0.1, 0.1, 0.0}, {0.0, 0.7, 1.0});
  EXPECT_NE(refusal_of(wall_table(narrow, "blade")).message.find("it must span the bed's width"),
            std::string::npos);
  // The same box standing in the bed is a fixture, not a blade: accepted.
  EXPECT_EQ(simulation::process_setup(parse(wall_table(ahead, "fixed"))).spec.mesh_walls.size(),
            1u);
}

TEST(WallKeys, TheBedFingerprintCountsTheWallAndItsFilesContent) {
  // The campaign store reuses a bed by its fingerprint: a bed poured with another wall, or with
  // the same file name holding another mesh, is another bed.
  const std::string file = box_stl("dmls_fixture.stl", {0.2, -0.1, 0.0}, {0.3, 0.7, 0.5});
  const std::string with_wall = wall_table(file, "fixed");
  const std::string first = campaign::bed_fingerprint(parse(with_wall));
  EXPECT_EQ(campaign::bed_fingerprint(parse(with_wall)), first) << "the same input, the same bed";
  EXPECT_NE(campaign::bed_fingerprint(parse("[bed]\nlength = \"0.6 mm\"\nwidth = \"0.6 mm\"\n")),
            first);
  box_stl("dmls_fixture.stl", {0.2, -0.1, 0.0}, {0.35, 0.7, 0.5});  // edited under its name
  EXPECT_NE(campaign::bed_fingerprint(parse(with_wall)), first);
}

}  // namespace
}  // namespace dmls::config
