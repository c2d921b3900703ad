// The store's HDF5 writer keeps attributes larger than the 64 KiB of HDF5's original file format
// (campaign.h5 holds surrogate.json whole as one; with replicates it passed 64 KiB and the run
// stopped with "HDF5 could not create attribute json of /surrogate").

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "reports/hdf5_file.hpp"
#include "store/hdf5_writer.hpp"

namespace {

TEST(Hdf5Writer, KeepsAnAttributeLargerThan64KiB) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "dmls_large_attribute.h5";
  std::string text(200 * 1024, 'x');
  text.back() = 'y';
  {
    dmls::store::Hdf5Writer h5(file, dmls::store::Hdf5Writer::Mode::create);
    h5.group("/surrogate");
    h5.attribute("/surrogate", "json", text);
  }
  EXPECT_EQ(dmls::reports::Hdf5File(file).string_attribute("/surrogate", "json"), text);
  std::filesystem::remove(file);
}

}  // namespace
