#pragma once
// Acquisition functions of efficient global optimisation, in closed form for a Gaussian
// prediction N(mean, sd²).

#include "optimizer/optimisation_terms.hpp"

namespace dmls::optimizer {

/// E[max(best - Y, 0)] for Y ~ N(mean, sd²): how much a point is expected to improve on the best
/// value so far when minimising. (best - mean) Phi(z) + sd phi(z) with z = (best - mean) / sd;
/// max(best - mean, 0) when sd = 0.
double expected_improvement(double mean, double sd, double best);

/// P(Y <= limit) or P(Y >= limit) for Y ~ N(mean, sd²); a step function when sd = 0.
double probability_of_feasibility(double mean, double sd, Relation relation, double limit);

}  // namespace dmls::optimizer
