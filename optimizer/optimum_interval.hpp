#pragma once
// How sure are we of where the optimum is? A parametric-bootstrap interval of its location.
//
// optimise() finds one point, the optimum of the surrogate's mean; but that mean was fitted to
// noisy observations, and other equally likely observations would have put it elsewhere. The
// report must say "laser.hatch = 0.12 mm (95 % interval 0.10-0.14 mm)", so that a user does not
// spend a build on a digit the data cannot pin down.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "optimizer/optimise.hpp"
#include "optimizer/surrogate.hpp"

namespace dmls::optimizer {

/// Where one free variable of the search space put the optimum over the resamples, in factor
/// units: the (1 - level) / 2 and (1 + level) / 2 empirical quantiles and the median. NaN when no
/// resample had a feasible optimum: unknown is not zero.
struct VariableInterval {
  std::string name{};
  double low = 0.0;
  double median = 0.0;
  double high = 0.0;
};

/// The intervals of the search space's variables, in its order, with how they were obtained.
struct OptimumInterval {
  std::vector<VariableInterval> variables{};
  double level = 0.95;
  int resamples = 0;   ///< drawn, the infeasible ones included
  int infeasible = 0;  ///< resamples whose optimum was infeasible or could not be found
};

/// The variance of each training observation as far as the model knows it, the noise the
/// bootstrap redraws. The best available estimate comes first: the data's own noise_variance
/// (measured from replicates; the variance of each point's mean, which is what y holds); else the
/// model's noise variance of an observation (a nugget, a polynomial's residual variance) when
/// positive, every observation then being one run; else, for an interpolator that claims no
/// noise, the squared leave-one-out RMSE, how far an observation falls from what the other points
/// predict. The last overstates pure noise by the model's own error, so an interpolator's interval
/// errs wide rather than claiming a precision nobody measured.
Eigen::VectorXd observation_noise_variance(const Surrogate& model);

/// The parametric bootstrap (Efron & Tibshirani 1993, An Introduction to the Bootstrap, ch. 6 and
/// 13; percentile intervals of an optimum's location as in del Castillo 2007, Process
/// Optimization, ch. 7): `resamples` times, each observation y_i is redrawn as y_i + e_i with
/// e_i ~ N(0, v_i) from observation_noise_variance, the model is refitted with its
/// hyperparameters kept (Surrogate::refit; the data's noise record is kept too), and its mean is
/// optimised again over the same space, sense and constraints. y_i + e_i rather than the fitted
/// value + e_i: with the hyperparameters kept the refitted mean is (very nearly, the model
/// being linear in y) the model's mean plus the smoothed perturbation, so the resampled optima
/// scatter around the model's own optimum instead of a twice-smoothed one. Held hyperparameters
/// also mean the interval cannot see their uncertainty, and it runs narrow: 95 % intervals of a
/// replicated 10-point kriging covered the true optimum in 86 % of campaigns.
/// Constraints are taken as given, not resampled: they usually bound other responses whose own
/// uncertainty is a question of feasibility, not of this interval. Each resample is searched with
/// the full settings: a cut budget moved constrained 3-factor intervals by a third of their
/// width, and 200 full searches of a 3-factor kriging take about 2 s. Resamples whose optimum is
/// infeasible, or whose refit or search fails, are counted and left out of the quantiles.
/// Deterministic for a seed (GSL's Mersenne twister). Throws std::invalid_argument for fewer than
/// 2 resamples, a level outside (0, 1), or settings optimise() rejects.
/// `refit` fits each resample; empty: objective.refit (hyperparameters kept). A factory that
/// re-estimates them (refit_anew, model_selection.hpp) lets the interval see their uncertainty,
/// at the cost of a likelihood search per resample.
OptimumInterval optimum_interval(const Surrogate& objective, const SearchSpace& space, Sense sense,
                                 const std::vector<Constraint>& constraints = {},
                                 const OptimiserSettings& settings = {}, int resamples = 200,
                                 unsigned long seed = 1, double level = 0.95,
                                 const SurrogateFactory& refit = {});

}  // namespace dmls::optimizer
