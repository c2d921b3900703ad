# Tests of optimizer/: surrogates, validation, optimisation, EGO, sensitivity and calibration, all
# against known answers (analytic functions, hand-computed fits, brute-force refits, coverage).
target_sources(dmls_tests PRIVATE
  test_anova.cpp
  test_ball_exclusion.cpp
  test_calibration_coverage.cpp
  test_cross_validation.cpp
  test_ego.cpp
  test_expected_improvement.cpp
  test_kriging.cpp
  test_least_squares.cpp
  test_mcmc.cpp
  test_noise_summary.cpp
  test_optimize.cpp
  test_optimum_interval.cpp
  test_pareto_front.cpp
  test_polynomial.cpp
  test_prior.cpp
  test_sobol.cpp
  test_stochastic_kriging.cpp
  test_surrogate_json.cpp
  test_training_noise.cpp
  test_unit_cube.cpp
)
# The noisy test data draw their noise from GSL's generators (test_functions.hpp).
target_link_libraries(dmls_tests PRIVATE GSL::gsl)
