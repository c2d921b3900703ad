# Tests of engine/insertion and engine/io.
target_sources(dmls_engine_tests PRIVATE
  test_insertion.cpp
  test_particle_csv.cpp
  test_size_distribution.cpp
  test_snapshot_hdf5.cpp
)
# The snapshot tests check the file layout with the HDF5 C API directly.
target_link_libraries(dmls_engine_tests PRIVATE hdf5::hdf5)
