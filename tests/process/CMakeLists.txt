# Tests of engine/process.
target_sources(dmls_engine_tests PRIVATE
  test_mesh_walls.cpp
  test_process_run.cpp
  test_recoat_walls.cpp
)
