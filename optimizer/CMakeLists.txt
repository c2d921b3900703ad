# Surrogates, validation, NLopt optimisation and sensitivity on tables of design points and
# responses, and the statistics of a model calibration (priors, weighted least squares, MCMC).
# Never depends on the engine or the study layer. Sobol' sequences come from design/ (dmls_design),
# random numbers and quantiles from GSL (private: no GSL type appears in a header).
add_subdirectory(design)

add_library(dmls_optimizer STATIC
  anova.cpp
  ball_exclusion.cpp
  cross_validation.cpp
  ego.cpp
  expected_improvement.cpp
  factor_space.cpp
  generalised_least_squares.cpp
  kernel.cpp
  kriging.cpp
  kriging_fit.cpp
  least_squares.cpp
  main_effects.cpp
  mcmc.cpp
  mcmc_diagnostics.cpp
  model_selection.cpp
  nlopt_support.cpp
  noise_summary.cpp
  optimisation_terms.cpp
  optimise.cpp
  optimum_interval.cpp
  pareto_front.cpp
  polynomial_basis.cpp
  polynomial_surface.cpp
  prior.cpp
  robust_cholesky.cpp
  search_space.cpp
  sobol_indices.cpp
  standardisation.cpp
  surrogate_json.cpp
  training_data.cpp
  unit_cube.cpp
  validation.cpp
)
dmls_public_headers(dmls_optimizer ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dmls_optimizer
  PUBLIC Eigen3::Eigen NLopt::nlopt nlohmann_json::nlohmann_json
  PRIVATE dmls_design GSL::gsl dmls_warnings)
