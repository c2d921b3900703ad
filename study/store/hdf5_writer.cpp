#include "hdf5_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <stdexcept>

namespace dmls::store {

namespace {

/// Closes an HDF5 identifier with the function that matches its kind.
struct Id {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  Id(hid_t value, herr_t (*closer)(hid_t)) : id(value), close(closer) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() {
    if (id >= 0 && close) close(id);
  }
};

}  // namespace

struct Hdf5Writer::Open {
  std::filesystem::path file;
  hid_t handle = -1;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("{}: HDF5 could not {}", file.string(), what));
  }
  hid_t check(hid_t id, const std::string& what) const {
    if (id < 0) fail(what);
    return id;
  }
  void check(herr_t status, const char* what, std::string_view path) const {
    if (status < 0) fail(fmt::format("{} {}", what, path));
  }
  hid_t dataset(std::string_view path, hid_t stored, std::size_t count) const {
    const hsize_t dims[1] = {count};
    const Id space(check(H5Screate_simple(1, dims, nullptr), "create a dataspace"), H5Sclose);
    return check(H5Dcreate2(handle, std::string(path).c_str(), stored, space.id, H5P_DEFAULT,
                            H5P_DEFAULT, H5P_DEFAULT),
                 fmt::format("create dataset {}", path));
  }
};

Hdf5Writer::Hdf5Writer(const std::filesystem::path& file, Mode mode)
    : open_(std::make_unique<Open>()) {
  open_->file = file;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, not stderr noise
  if (mode == Mode::append && std::filesystem::exists(file)) {
    open_->handle = open_->check(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "open the file");
  } else {
    // The 1.8 file format stores attributes densely, so that an attribute may exceed the 64 KiB
    // of the original format: campaign.h5 keeps surrogate.json whole as one.
    const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_libver_bounds(access, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
    open_->handle = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
    H5Pclose(access);
    open_->check(open_->handle, "create the file");
  }
}

Hdf5Writer::~Hdf5Writer() {
  if (open_ && open_->handle >= 0) H5Fclose(open_->handle);
}
Hdf5Writer::Hdf5Writer(Hdf5Writer&&) noexcept = default;
Hdf5Writer& Hdf5Writer::operator=(Hdf5Writer&&) noexcept = default;

bool Hdf5Writer::exists(std::string_view path) const {
  std::string prefix;
  std::size_t start = 1;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    prefix = std::string(path.substr(0, end));
    if (H5Lexists(open_->handle, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    start = end + 1;
  }
  return true;
}

void Hdf5Writer::group(std::string_view path) {
  std::size_t start = 1;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string prefix(path.substr(0, end));
    if (H5Lexists(open_->handle, prefix.c_str(), H5P_DEFAULT) <= 0) {
      const Id g(open_->check(H5Gcreate2(open_->handle, prefix.c_str(), H5P_DEFAULT, H5P_DEFAULT,
                                         H5P_DEFAULT),
                              fmt::format("create group {}", prefix)),
                 H5Gclose);
    }
    start = end + 1;
  }
}

void Hdf5Writer::remove(std::string_view path) {
  if (!exists(path)) return;
  open_->check(H5Ldelete(open_->handle, std::string(path).c_str(), H5P_DEFAULT), "remove", path);
}

void Hdf5Writer::write(std::string_view path, const std::vector<double>& values,
                       std::string_view unit) {
  const Id d(open_->dataset(path, H5T_IEEE_F64LE, values.size()), H5Dclose);
  open_->check(H5Dwrite(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
               "write", path);
  if (!unit.empty()) attribute(path, "unit", unit);
}

void Hdf5Writer::write(std::string_view path, const std::vector<std::int64_t>& values) {
  const Id d(open_->dataset(path, H5T_STD_I64LE, values.size()), H5Dclose);
  open_->check(H5Dwrite(d.id, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
               "write", path);
}

void Hdf5Writer::write(std::string_view path, const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const std::string& v : values) width = std::max(width, v.size());
  std::string packed(width * values.size(), '\0');
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::copy(values[k].begin(), values[k].end(), packed.begin() + static_cast<long>(k * width));
  }
  const Id type(open_->check(H5Tcopy(H5T_C_S1), "copy the string type"), H5Tclose);
  open_->check(H5Tset_size(type.id, width), "size the string type of", path);
  open_->check(H5Tset_strpad(type.id, H5T_STR_NULLPAD), "pad the string type of", path);
  const Id d(open_->dataset(path, type.id, values.size()), H5Dclose);
  open_->check(H5Dwrite(d.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()), "write",
               path);
}

void Hdf5Writer::attribute(std::string_view object, std::string_view name, std::string_view value) {
  const std::string text = value.empty() ? std::string(1, '\0') : std::string(value);
  const Id type(open_->check(H5Tcopy(H5T_C_S1), "copy the string type"), H5Tclose);
  open_->check(H5Tset_size(type.id, text.size()), "size an attribute of", object);
  open_->check(H5Tset_strpad(type.id, H5T_STR_NULLPAD), "pad an attribute of", object);
  const Id space(open_->check(H5Screate(H5S_SCALAR), "create a scalar dataspace"), H5Sclose);
  const std::string obj(object), key(name);
  if (H5Aexists_by_name(open_->handle, obj.c_str(), key.c_str(), H5P_DEFAULT) > 0) {
    H5Adelete_by_name(open_->handle, obj.c_str(), key.c_str(), H5P_DEFAULT);
  }
  const Id a(open_->check(H5Acreate_by_name(open_->handle, obj.c_str(), key.c_str(), type.id,
                                            space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                          fmt::format("create attribute {} of {}", name, object)),
             H5Aclose);
  open_->check(H5Awrite(a.id, type.id, text.data()), "write an attribute of", object);
}

void Hdf5Writer::attribute(std::string_view object, std::string_view name, double value) {
  const Id space(open_->check(H5Screate(H5S_SCALAR), "create a scalar dataspace"), H5Sclose);
  const std::string obj(object), key(name);
  if (H5Aexists_by_name(open_->handle, obj.c_str(), key.c_str(), H5P_DEFAULT) > 0) {
    H5Adelete_by_name(open_->handle, obj.c_str(), key.c_str(), H5P_DEFAULT);
  }
  const Id a(open_->check(H5Acreate_by_name(open_->handle, obj.c_str(), key.c_str(), H5T_IEEE_F64LE,
                                            space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                          fmt::format("create attribute {} of {}", name, object)),
             H5Aclose);
  open_->check(H5Awrite(a.id, H5T_NATIVE_DOUBLE, &value), "write an attribute of", object);
}

void Hdf5Writer::flush() {
  open_->check(H5Fflush(open_->handle, H5F_SCOPE_GLOBAL), "flush", open_->file.string());
}

}  // namespace dmls::store
