# Tests of optimizer/design: space-filling designs and their metrics.
target_sources(dmls_tests PRIVATE
  test_design_inputs.cpp
  test_design_method.cpp
  test_design_rng.cpp
  test_discrepancy.cpp
  test_distance_criteria.cpp
  test_full_factorial.cpp
  test_latin_hypercube.cpp
  test_maximin_latin_hypercube.cpp
  test_sobol_design.cpp
  test_swap_criterion.cpp
)
