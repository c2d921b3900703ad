# Space-filling designs on the unit cube and their metrics: Latin hypercubes (random, maximin),
# Sobol' sequences, full factorials, minimum distance, phi_p and the centred L2 discrepancy. Used by
# the optimizer (Sobol' starts and sample points) and by campaigns (design points); depends on
# nothing of ours. Its headers are named design/... (dmls_public_headers, the top CMakeLists.txt).
add_library(dmls_design STATIC
  design_method.cpp
  design_rng.cpp
  discrepancy.cpp
  distance_criteria.cpp
  full_factorial.cpp
  input_checks.cpp
  latin_hypercube.cpp
  maximin_latin_hypercube.cpp
  sobol_design.cpp
  swap_criterion.cpp
)
dmls_public_headers(dmls_design ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dmls_design PUBLIC Eigen3::Eigen PRIVATE GSL::gsl fmt::fmt dmls_warnings)
