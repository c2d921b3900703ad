// Tests of the ParaView writer (reports/vtk_polydata.hpp): the arrays decode to what was written,
// their byte counts match the header and the declared sizes, the cells are consistent, the .pvd
// lists the files with their times, and sizes that do not match are refused.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "csv/text_file.hpp"
#include "reports/vtk_polydata.hpp"
#include "support/vtk_checks.hpp"

namespace {

namespace fs = std::filesystem;
using dmls::reports::vtk_array;
using dmls::reports::VtkPolyData;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dmls_vtk_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(VtkPolyData, ArraysDecodeToTheValuesWritten) {
  const fs::path dir = scratch("arrays");
  VtkPolyData data({{0, 0, 0}, {1, 0, 0}, {0, 2, 3}});
  data.add_vertex_per_point();
  data.set_time(0.25);
  data.add_point_array(vtk_array("temperature", std::vector<double>{300.0, 1500.5, 294.16}));
  data.add_point_array(vtk_array("id", std::vector<std::int64_t>{7, 8, 9}));
  data.add_point_array(vtk_array("velocity", std::vector<double>(9, -1.5), 3));
  data.write(dir / "p.vtp");
  const std::string xml = dmls::csv::read_text(dir / "p.vtp");
  EXPECT_EQ(dmls::testing::xml_count(xml, "NumberOfPoints"), 3u);
  EXPECT_EQ(dmls::testing::xml_count(xml, "NumberOfVerts"), 3u);
  bool saw_temperature = false, saw_time = false;
  for (const auto& a : dmls::testing::decoded_arrays(xml)) {
    if (a.name == "temperature") {
      ASSERT_EQ(dmls::testing::tuples(a), 3u);
      double second = 0.0;
      std::memcpy(&second, a.bytes.data() + 8, 8);
      EXPECT_EQ(second, 1500.5);
      saw_temperature = true;
    }
    if (a.name == "velocity") {
      EXPECT_EQ(a.components, 3u);
    }
    if (a.name == "Points") {
      EXPECT_EQ(dmls::testing::tuples(a), 3u);
    }
    if (a.name == "TimeValue") saw_time = true;
  }
  EXPECT_TRUE(saw_temperature);
  EXPECT_TRUE(saw_time);
}

TEST(VtkPolyData, PolygonsAndLinesCountAsCells) {
  const fs::path dir = scratch("cells");
  VtkPolyData data({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  data.add_polygon({0, 1, 2, 3});
  data.add_line({0, 2});
  data.add_cell_array(vtk_array("kind", std::vector<std::int32_t>{1, 2}));
  data.write(dir / "c.vtp");
  const std::string xml = dmls::csv::read_text(dir / "c.vtp");
  EXPECT_EQ(dmls::testing::xml_count(xml, "NumberOfPolys"), 1u);
  EXPECT_EQ(dmls::testing::xml_count(xml, "NumberOfLines"), 1u);
  EXPECT_EQ(xml.find("TimeValue"), std::string::npos) << "no time was set";
  EXPECT_EQ(dmls::testing::decoded_arrays(xml).size(), 1u + 1u + 6u);  // kind, points, 3 x 2
}

TEST(VtkPolyData, RefusesArraysOfTheWrongLength) {
  VtkPolyData data({{0, 0, 0}, {1, 0, 0}});
  EXPECT_THROW(data.add_point_array(vtk_array("t", std::vector<double>{1.0})),
               std::invalid_argument);
  EXPECT_THROW(data.add_cell_array(vtk_array("c", std::vector<std::int32_t>{1})),
               std::invalid_argument);
}

TEST(VtkPolyData, CollectionListsFilesWithTheirTimes) {
  const fs::path dir = scratch("pvd");
  dmls::reports::write_pvd(dir / "s.pvd", {{0.0, "a.vtp"}, {0.125, "b.vtp"}});
  const std::string xml = dmls::csv::read_text(dir / "s.pvd");
  EXPECT_NE(xml.find("timestep=\"0\" part=\"0\" file=\"a.vtp\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("timestep=\"0.125\" part=\"0\" file=\"b.vtp\""), std::string::npos) << xml;
}

}  // namespace
