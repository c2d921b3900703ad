#pragma once
// A small writer of HDF5 files for the study layer's results: groups of named columns.
//
// Results are stored so that h5dump and h5py read them without our code: each column is a 1-D
// dataset of doubles, 64-bit integers or fixed-length strings, with a "unit" attribute where it
// has one. Every HDF5 failure throws std::runtime_error naming the file. HDF5 is not thread-safe:
// one thread writes.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace dmls::store {

class Hdf5Writer {
 public:
  enum class Mode { create, append };
  Hdf5Writer(const std::filesystem::path& file, Mode mode);
  ~Hdf5Writer();
  Hdf5Writer(Hdf5Writer&&) noexcept;
  Hdf5Writer& operator=(Hdf5Writer&&) noexcept;

  /// Creates the group and its parents ("/points/000003"); no-op when it exists.
  void group(std::string_view path);
  bool exists(std::string_view path) const;
  /// Removes a dataset or group (to rewrite it).
  void remove(std::string_view path);
  void write(std::string_view path, const std::vector<double>& values, std::string_view unit = {});
  void write(std::string_view path, const std::vector<std::int64_t>& values);
  void write(std::string_view path, const std::vector<std::string>& values);
  void attribute(std::string_view object, std::string_view name, std::string_view value);
  void attribute(std::string_view object, std::string_view name, double value);
  void flush();

 private:
  struct Open;
  std::unique_ptr<Open> open_;
};

}  // namespace dmls::store
