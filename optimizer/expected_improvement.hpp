#pragma once
// Acquisition functions of efficient global optimisation, in closed form for a Gaussian
// prediction N(mean, sd²).

#include "optimizer/optimisation_terms.hpp"

namespace dmls::optimizer {

/// E[max(best - Y, 0)] for Y ~ N(mean, sd²): how much a point is expected to improve on the best
/// value so far when minimising. (best - mean) Phi(z) + sd phi(z) with z = (best - mean) / sd;
/// max(best - mean, 0) when sd = 0.
double expected_improvement(double mean, double sd, double best);

/// Augmented expected improvement (Huang, Allen, Notz & Zeng 2006, J. Global Optimization
/// 34:441-466) for a noisy response, minimising: expected_improvement(mean, sd, effective_best)
/// × (1 - noise_sd / sqrt(sd² + noise_sd²)), where sd is that of the noise-free mean, noise_sd that
/// of one new run and effective_best the model's mean at the training point minimising mean + sd.
/// The factor discounts points whose mean is already known well relative to the noise: another
/// run there mostly measures noise, so it falls to 0 as sd -> 0. Plain EI when noise_sd = 0.
double augmented_expected_improvement(double mean, double sd, double effective_best,
                                      double noise_sd);

/// P(Y <= limit) or P(Y >= limit) for Y ~ N(mean, sd²); a step function when sd = 0.
double probability_of_feasibility(double mean, double sd, Relation relation, double limit);

}  // namespace dmls::optimizer
