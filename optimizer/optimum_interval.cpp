#include "optimizer/optimum_interval.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dmls::optimizer {
namespace {

/// The same points with responses y + e, e_i ~ N(0, variance_i), and the same noise record: the
/// refit must smooth the redrawn means by the same known amount as the original fit.
TrainingData redrawn(const TrainingData& data, const Eigen::VectorXd& sd, gsl_rng* rng) {
  Eigen::VectorXd y = data.y();
  for (Eigen::Index i = 0; i < y.size(); ++i) y(i) += gsl_ran_gaussian(rng, sd(i));
  if (!data.has_noise()) return TrainingData(data.space(), data.x(), std::move(y));
  return TrainingData(data.space(), data.x(), std::move(y), data.noise_variance(),
                      data.replicates());
}

/// The optimum's free variables for one resample, or nothing when the refit or the search fails
/// or the optimum breaks a constraint: such a resample says where no feasible optimum is.
std::optional<Eigen::VectorXd> resampled_optimum(const SurrogateFactory& refit,
                                                 const TrainingData& data, const SearchSpace& space,
                                                 Sense sense,
                                                 const std::vector<Constraint>& constraints,
                                                 const OptimiserSettings& settings) {
  std::shared_ptr<const Surrogate> refitted;
  try {
    refitted = refit(data);
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // degenerate redraw, e.g. a factorisation singular beyond jitter
  }
  OptimisationResult result;
  try {
    result = optimise(space, mean_of(refitted), sense, constraints, settings);
  } catch (const std::runtime_error&) {
    return std::nullopt;  // NLopt gave up on this resample; bad settings throw invalid_argument
  }
  if (!result.feasible) return std::nullopt;
  Eigen::VectorXd values(static_cast<Eigen::Index>(result.variables.size()));
  for (std::size_t k = 0; k < result.variables.size(); ++k) {
    values(static_cast<Eigen::Index>(k)) = result.variables[k].value;
  }
  return values;
}

VariableInterval interval_of(std::string name, std::vector<double> values, double level) {
  constexpr double unknown = std::numeric_limits<double>::quiet_NaN();
  if (values.empty()) return {std::move(name), unknown, unknown, unknown};
  std::sort(values.begin(), values.end());
  const auto quantile = [&values](double p) {
    return gsl_stats_quantile_from_sorted_data(values.data(), 1, values.size(), p);
  };
  return {std::move(name), quantile(0.5 * (1.0 - level)), quantile(0.5),
          quantile(0.5 * (1.0 + level))};
}

}  // namespace

Eigen::VectorXd observation_noise_variance(const Surrogate& model) {
  const TrainingData& data = model.data();
  if (data.has_noise()) return data.noise_variance();
  const double model_noise = model.predict(data.x().topRows(1)).noise_variance;
  const double variance =
      model_noise > 0.0 ? model_noise : model.leave_one_out().rmse * model.leave_one_out().rmse;
  return Eigen::VectorXd::Constant(data.size(), variance);
}

OptimumInterval optimum_interval(const Surrogate& objective, const SearchSpace& space, Sense sense,
                                 const std::vector<Constraint>& constraints,
                                 const OptimiserSettings& settings, int resamples,
                                 unsigned long seed, double level, const SurrogateFactory& refit) {
  if (resamples < 2) {
    throw std::invalid_argument("an optimum interval needs at least 2 resamples, got " +
                                std::to_string(resamples));
  }
  if (!(level > 0.0 && level < 1.0)) {
    throw std::invalid_argument("an optimum interval's level must lie in (0, 1), got " +
                                std::to_string(level));
  }
  const Eigen::VectorXd sd = observation_noise_variance(objective).cwiseSqrt();
  const SurrogateFactory fit =
      refit ? refit : [&objective](const TrainingData& d) { return objective.refit(d); };
  const std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                              &gsl_rng_free);
  gsl_rng_set(rng.get(), seed);

  const auto dimension = static_cast<std::size_t>(space.dimension());
  std::vector<std::vector<double>> optima(dimension);
  OptimumInterval interval;
  interval.level = level;
  interval.resamples = resamples;
  for (int b = 0; b < resamples; ++b) {
    const TrainingData data = redrawn(objective.data(), sd, rng.get());
    const std::optional<Eigen::VectorXd> optimum =
        resampled_optimum(fit, data, space, sense, constraints, settings);
    if (!optimum) {
      ++interval.infeasible;
      continue;
    }
    for (std::size_t k = 0; k < dimension; ++k) {
      optima[k].push_back((*optimum)(static_cast<Eigen::Index>(k)));
    }
  }
  for (std::size_t k = 0; k < dimension; ++k) {
    interval.variables.push_back(interval_of(
        space.variables().factor(static_cast<Eigen::Index>(k)).name, std::move(optima[k]), level));
  }
  return interval;
}

}  // namespace dmls::optimizer
