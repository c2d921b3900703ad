// Tests of HDF5 snapshots (engine/io/snapshot_hdf5.hpp). The layout and units are checked with the
// HDF5 C API directly, and with h5dump when it is installed, not only through our own reader.

#include <gtest/gtest.h>
#include <hdf5.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/insertion/rng.hpp"
#include "engine/io/snapshot_hdf5.hpp"
#include "support.hpp"

namespace dmls::engine {
namespace {

using testing_support::TempFolder;

// A bed with every stored field set to something a reader could not guess: masses that do not
// follow from one density, ids with gaps, spins and heat flows.
Particles busy_bed(std::size_t n) {
  Rng rng(77);
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    p.add({.position = {rng.uniform(0, 1e-3), rng.uniform(0, 1e-3), rng.uniform(0, 1e-3)},
           .velocity = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)},
           .angular_velocity = {rng.uniform(-1e3, 1e3), 0.0, rng.uniform(-1e3, 1e3)},
           .radius = rng.uniform(5e-6, 30e-6),
           .density = rng.uniform(4000, 9000),
           .material = static_cast<std::int32_t>(i % 4),
           .temperature = rng.uniform(300, 2000)});
    p.mass.back() *= 1.0 + rng.uniform(0, 1e-3);
    p.inertia.back() = rng.uniform(1e-20, 1e-18);
    p.heat_flow.back() = rng.uniform(-1e-3, 1e-3);
    p.peak_temperature.back() = p.temperature.back() + rng.uniform(0.0, 100.0);
    p.thermal_state.back() = static_cast<std::uint8_t>(i % 8);
    p.id.back() = static_cast<std::int64_t>(10 * i + 3);
  }
  return p;
}

template <typename T>
void expect_same_array(const std::vector<T>& a, const std::vector<T>& b, const char* name) {
  ASSERT_EQ(a.size(), b.size()) << name;
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(T)), 0) << name;
}

TEST(SnapshotHdf5, RoundTripRestoresEveryFieldExactly) {
  const TempFolder folder;
  const Particles first = busy_bed(300);
  const Particles second = busy_bed(250);
  {
    SnapshotWriter writer(folder / "run.h5");
    EXPECT_EQ(writer.write(first, 0.0, 0, "settle"), "000001");
    EXPECT_EQ(writer.write(second, 1.25e-3, 2500, "laser scan"), "000002");
  }
  const Snapshot s = read_snapshot(folder / "run.h5", "000002");
  EXPECT_EQ(s.time, 1.25e-3);
  EXPECT_EQ(s.step, 2500);
  EXPECT_EQ(s.stage, "laser scan");
  const Particles& p = s.particles;
  expect_same_array(p.position, second.position, "position");
  expect_same_array(p.velocity, second.velocity, "velocity");
  expect_same_array(p.angular_velocity, second.angular_velocity, "angular_velocity");
  expect_same_array(p.radius, second.radius, "radius");
  expect_same_array(p.mass, second.mass, "mass");
  expect_same_array(p.inertia, second.inertia, "inertia");
  expect_same_array(p.temperature, second.temperature, "temperature");
  expect_same_array(p.heat_flow, second.heat_flow, "heat_flow");
  expect_same_array(p.peak_temperature, second.peak_temperature, "peak_temperature");
  expect_same_array(p.thermal_state, second.thermal_state, "thermal_state");
  expect_same_array(p.id, second.id, "id");
  expect_same_array(p.material, second.material, "material");
  expect_same_array(p.force, std::vector<Vec3>(250), "force");
  EXPECT_EQ(read_snapshot(folder / "run.h5", "000001").particles.size(), 300u);
}

TEST(SnapshotHdf5, EmptyBedRoundTrips) {
  const TempFolder folder;
  SnapshotWriter(folder / "empty.h5").write(Particles{}, 0.5, 7, "");
  const Snapshot s = read_snapshot(folder / "empty.h5", "000001");
  EXPECT_TRUE(s.particles.empty());
  EXPECT_EQ(s.step, 7);
  EXPECT_EQ(s.stage, "");
}

TEST(SnapshotHdf5, ReopeningContinuesTheNumbering) {
  const TempFolder folder;
  SnapshotWriter(folder / "run.h5").write(busy_bed(5), 0.0, 0, "a");
  SnapshotWriter writer(folder / "run.h5");
  EXPECT_EQ(writer.write(busy_bed(5), 1.0, 10, "b"), "000002");
  EXPECT_EQ(list_snapshots(folder / "run.h5"), (std::vector<std::string>{"000001", "000002"}));
}

// The unit attribute of /snapshots/000001/<dataset>, read with the plain C API.
std::string unit_of(hid_t file, const std::string& dataset) {
  const std::string path = "/snapshots/000001/" + dataset;
  const hid_t attribute = H5Aopen_by_name(file, path.c_str(), "unit", H5P_DEFAULT, H5P_DEFAULT);
  if (attribute < 0) return "<missing>";
  const hid_t type = H5Aget_type(attribute);
  std::string value(H5Tget_size(type), '\0');
  H5Aread(attribute, type, value.data());
  H5Tclose(type);
  H5Aclose(attribute);
  return value.substr(0, value.find('\0'));
}

TEST(SnapshotHdf5, DatasetsCarryTheirUnitsAndShapes) {
  const TempFolder folder;
  SnapshotWriter(folder / "run.h5").write(busy_bed(12), 0.0, 0, "settle");
  const std::map<std::string, std::string> expected = {{"position", "m"},
                                                       {"velocity", "m/s"},
                                                       {"angular_velocity", "rad/s"},
                                                       {"radius", "m"},
                                                       {"mass", "kg"},
                                                       {"inertia", "kg m^2"},
                                                       {"temperature", "K"},
                                                       {"heat_flow", "W"},
                                                       {"id", "1"},
                                                       {"material", "1"},
                                                       {"peak_temperature", "K"},
                                                       {"time_sintering", "s"},
                                                       {"thermal_state", "1"}};
  const hid_t file = H5Fopen((folder / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const auto& [name, unit] : expected) EXPECT_EQ(unit_of(file, name), unit) << name;
  const hid_t set = H5Dopen2(file, "/snapshots/000001/position", H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::array<hsize_t, 2> dims{};
  EXPECT_EQ(H5Sget_simple_extent_ndims(space), 2);
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  EXPECT_EQ(dims[0], 12u);
  EXPECT_EQ(dims[1], 3u);
  for (const char* attribute : {"time", "step", "stage"}) {
    EXPECT_GT(H5Aexists_by_name(file, "/snapshots/000001", attribute, H5P_DEFAULT), 0) << attribute;
  }
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(file);
}

TEST(SnapshotHdf5, H5dumpReadsTheFile) {
  if (std::system("command -v h5dump > /dev/null 2>&1") != 0) GTEST_SKIP() << "no h5dump";
  const TempFolder folder;
  SnapshotWriter(folder / "run.h5").write(busy_bed(3), 0.0, 0, "settle");
  const std::string command = "h5dump -H '" + (folder / "run.h5").string() + "' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  ASSERT_TRUE(pipe);
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get())) output += buffer.data();
  EXPECT_EQ(pclose(pipe.release()), 0) << output;
  EXPECT_NE(output.find("GROUP \"000001\""), std::string::npos) << output;
  EXPECT_NE(output.find("DATASET \"position\""), std::string::npos) << output;
  EXPECT_NE(output.find("( 3, 3 )"), std::string::npos) << output;
}

void expect_error(const std::function<void()>& action, const std::filesystem::path& file,
                  const std::string& fragment) {
  try {
    action();
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

TEST(SnapshotHdf5, FailuresNameTheFile) {
  const TempFolder folder;
  const auto text = folder / "notes.txt";
  std::ofstream(text) << "not hdf5\n";
  expect_error([&] { SnapshotWriter writer(text); }, text, "is not an HDF5 file");
  expect_error([&] { read_snapshot(text, "000001"); }, text, "is not an HDF5 file");
  const auto absent = folder / "absent.h5";
  expect_error([&] { read_snapshot(absent, "000001"); }, absent, "does not exist");
  const auto run = folder / "run.h5";
  SnapshotWriter(run).write(busy_bed(2), 0.0, 0, "a");
  expect_error([&] { read_snapshot(run, "000009"); }, run, "has no snapshot '000009'");
  expect_error([&] { read_snapshot(run, "../x"); }, run, "has no snapshot '../x'");
}

}  // namespace
}  // namespace dmls::engine
