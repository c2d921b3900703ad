# The DEM + thermal engine: particles, contacts, walls, integrator, conduction, lasers, stages.
# It knows nothing of the study layer.
add_library(dmls_engine STATIC
  cell_grid.cpp
  contact/contact_coefficients.cpp
  contact_time_scales.cpp
  time_step_check.cpp
  conduction_stability.cpp
  dem_system.cpp
  energy_budget.cpp
  material.cpp
  spatial_order.cpp
  neighbor_list.cpp
  openmp_wait.cpp
  pair_slots.cpp
  particles.cpp
  thread_governor.cpp
  wall_candidates.cpp
  wall_contacts.cpp
)
dmls_public_headers(dmls_engine ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dmls_engine PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen
                                  PRIVATE dmls_warnings dmls_native GSL::gsl hdf5::hdf5 fmt::fmt)
add_subdirectory(walls)
add_subdirectory(insertion)
add_subdirectory(io)
add_subdirectory(laser)
add_subdirectory(thermal)
add_subdirectory(process)
