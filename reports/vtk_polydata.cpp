#include "vtk_polydata.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "csv/text_file.hpp"
#include "reports/base64.hpp"

namespace dmls::reports {

static_assert(std::endian::native == std::endian::little,
              "the .vtp writer declares byte_order=\"LittleEndian\" and writes native bytes");

namespace {

template <typename T>
VtkArray raw_array(std::string name, const char* type, const std::vector<T>& values,
                   int components) {
  VtkArray array{std::move(name), type, components,
                 values.size() / static_cast<std::size_t>(components),
                 std::vector<std::uint8_t>(values.size() * sizeof(T))};
  if (!values.empty()) std::memcpy(array.bytes.data(), values.data(), array.bytes.size());
  return array;
}

/// The array as VTK's inline binary: base64 of the UInt64 byte count and the bytes together.
std::string encoded(const VtkArray& array) {
  const std::uint64_t count = array.bytes.size();
  std::vector<std::uint8_t> block(sizeof count + array.bytes.size());
  std::memcpy(block.data(), &count, sizeof count);
  if (!array.bytes.empty()) {
    std::memcpy(block.data() + sizeof count, array.bytes.data(), array.bytes.size());
  }
  return base64_encode(block);
}

std::string data_array_xml(const VtkArray& array) {
  return fmt::format(
      "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"binary\">\n"
      "          {}\n        </DataArray>\n",
      array.type, array.name, array.components, encoded(array));
}

std::string arrays_xml(const char* element, const std::vector<VtkArray>& arrays) {
  std::string text = fmt::format("      <{}>\n", element);
  for (const VtkArray& a : arrays) text += data_array_xml(a);
  return text + fmt::format("      </{}>\n", element);
}

void append_cell(std::vector<std::int64_t>& connectivity, std::vector<std::int64_t>& offsets,
                 const std::vector<std::int64_t>& indices) {
  connectivity.insert(connectivity.end(), indices.begin(), indices.end());
  offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
}

}  // namespace

VtkArray vtk_array(std::string name, const std::vector<double>& values, int components) {
  return raw_array(std::move(name), "Float64", values, components);
}
VtkArray vtk_array(std::string name, const std::vector<std::int64_t>& values) {
  return raw_array(std::move(name), "Int64", values, 1);
}
VtkArray vtk_array(std::string name, const std::vector<std::int32_t>& values) {
  return raw_array(std::move(name), "Int32", values, 1);
}
VtkArray vtk_array(std::string name, const std::vector<std::uint8_t>& values) {
  return raw_array(std::move(name), "UInt8", values, 1);
}

VtkPolyData::VtkPolyData(const std::vector<std::array<double, 3>>& points)
    : point_count_(points.size()) {
  std::vector<double> flat;
  flat.reserve(3 * points.size());
  for (const auto& p : points) flat.insert(flat.end(), p.begin(), p.end());
  points_ = vtk_array("Points", flat, 3);
}

void VtkPolyData::add_vertex_per_point() {
  for (std::size_t i = 0; i < point_count_; ++i) {
    append_cell(vertices_.connectivity, vertices_.offsets, {static_cast<std::int64_t>(i)});
  }
}

void VtkPolyData::add_line(const std::vector<std::int64_t>& indices) {
  append_cell(lines_.connectivity, lines_.offsets, indices);
}

void VtkPolyData::add_polygon(const std::vector<std::int64_t>& indices) {
  append_cell(polygons_.connectivity, polygons_.offsets, indices);
}

void VtkPolyData::add_point_array(VtkArray array) {
  if (array.tuples != point_count_) {
    throw std::invalid_argument(fmt::format("VTK point array '{}' has {} tuples for {} points",
                                            array.name, array.tuples, point_count_));
  }
  point_arrays_.push_back(std::move(array));
}

void VtkPolyData::add_cell_array(VtkArray array) {
  if (array.tuples != cell_count()) {
    throw std::invalid_argument(fmt::format("VTK cell array '{}' has {} tuples for {} cells",
                                            array.name, array.tuples, cell_count()));
  }
  cell_arrays_.push_back(std::move(array));
}

std::size_t VtkPolyData::cell_count() const {
  return vertices_.offsets.size() + lines_.offsets.size() + polygons_.offsets.size();
}

std::string VtkPolyData::xml() const {
  std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n  <PolyData>\n";
  if (time_) {
    text += "    <FieldData>\n";
    const VtkArray time = vtk_array("TimeValue", std::vector<double>{*time_});
    text += fmt::format(
        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"binary\">\n        {}\n      </DataArray>\n",
        encoded(time));
    text += "    </FieldData>\n";
  }
  text += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
      point_count_, vertices_.offsets.size(), lines_.offsets.size(), polygons_.offsets.size());
  text += arrays_xml("PointData", point_arrays_);
  text += arrays_xml("CellData", cell_arrays_);
  text += arrays_xml("Points", {points_});
  const std::pair<const char*, const Cells*> kinds[] = {
      {"Verts", &vertices_}, {"Lines", &lines_}, {"Polys", &polygons_}};
  for (const auto& [element, cells] : kinds) {
    text += arrays_xml(element, {vtk_array("connectivity", cells->connectivity),
                                 vtk_array("offsets", cells->offsets)});
  }
  return text + "    </Piece>\n  </PolyData>\n</VTKFile>\n";
}

void VtkPolyData::write(const std::filesystem::path& file) const {
  csv::write_text_atomically(file, xml());
}

void write_pvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries) {
  std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    text +=
        fmt::format("    <DataSet timestep=\"{:.17g}\" part=\"0\" file=\"{}\"/>\n", e.time, e.file);
  }
  csv::write_text_atomically(file, text + "  </Collection>\n</VTKFile>\n");
}

}  // namespace dmls::reports
