# Tests of engine/laser.
target_sources(dmls_engine_tests PRIVATE
  test_rosenthal.cpp
  test_scan_path.cpp
  test_surface_depth.cpp
  test_surface_beam.cpp
  test_top_view.cpp
)
