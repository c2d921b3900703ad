#pragma once
// One-way analysis of variance of replicated points: is the factors' effect distinguishable from
// the noise?
//
// With replicates, the scatter of the point means can be set against the scatter of the runs
// within a point without any model: if the factors did nothing, both would estimate the same
// noise variance. This is the primary test when a campaign replicates its points; a surrogate's
// noise summary (noise_summary.hpp) serves when it does not.

#include <Eigen/Core>

#include "optimizer/training_data.hpp"

namespace dmls::optimizer {

/// The F-test of one-way ANOVA (e.g. Montgomery, Design and Analysis of Experiments, ch. 3).
struct AnovaTest {
  double f = 0.0;            ///< between-point over within-point mean square
  double between_dof = 0.0;  ///< points - 1
  double within_dof = 0.0;   ///< runs - points
  double p_value = 1.0;      ///< P(F' >= f) for F' ~ F(between_dof, within_dof)
};

/// The test from per-point means, sample variances (divisor n_i - 1) and run counts n_i: with
/// N runs over k points and grand mean m = sum n_i mean_i / N, F = [sum n_i (mean_i - m)^2 /
/// (k - 1)] / [sum (n_i - 1) s_i^2 / (N - k)], the p-value from GSL's gsl_cdf_fdist_Q. When the
/// runs of every point agree exactly (a deterministic response) and the means differ, F is
/// infinite and p is 0. Throws std::invalid_argument for mismatched sizes, fewer than 2 points,
/// no replicate (N = k), counts below 1, negative or non-finite values, or no variation at all.
AnovaTest one_way_anova(const Eigen::VectorXd& means, const Eigen::VectorXd& variances,
                        const Eigen::VectorXd& counts);

/// The test on replicated training data: means y, sample variances n_i × noise_variance(i),
/// counts replicates(). Throws std::invalid_argument as above and when the noise is unknown.
AnovaTest one_way_anova(const TrainingData& data);

}  // namespace dmls::optimizer
