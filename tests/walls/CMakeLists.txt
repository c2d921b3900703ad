# Tests of engine/walls.
target_sources(dmls_engine_tests PRIVATE
  test_box_wall.cpp
  test_cylinder_wall.cpp
  test_frustum_wall.cpp
  test_plane_wall.cpp
  test_rectangle_wall.cpp
  test_stl_reader.cpp
  test_triangle_grid.cpp
  test_triangle_mesh.cpp
  test_wall.cpp
)
