#include "campaign/analyse/better_point.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>

#include "campaign/plan/responses.hpp"
#include "campaign/store/point_means.hpp"

namespace dmls::campaign {

namespace {

ReplicateSpread spread_at(const std::map<int, std::vector<double>>& values, int id) {
  const auto found = values.find(id);
  return spread_of(found == values.end() ? std::vector<double>{} : found->second);
}

/// The successful replicates' values, by point, of each constraint's response, gathered once
/// for all the points feasible() judges.
using ConstraintValues = std::vector<std::map<int, std::vector<double>>>;

ConstraintValues constraint_values(const AnalysisSettings& settings, const Records& records) {
  ConstraintValues values;
  for (const ResponseConstraint& c : settings.constraints) {
    values.push_back(values_by_point(records, response_index(c.response)));
  }
  return values;
}

/// Whether point `id` meets every constraint: derived columns by their formula, responses by the
/// point's mean.
bool feasible(const config::Config& config, const AnalysisSettings& settings, const Plan& plan,
              const ConstraintValues& values, int id) {
  const auto derived = derived_columns(point_config(config, plan, id - 1));
  for (std::size_t k = 0; k < settings.constraints.size(); ++k) {
    const ResponseConstraint& c = settings.constraints[k];
    const auto column = std::find_if(derived.begin(), derived.end(),
                                     [&](const auto& d) { return d.first == c.response; });
    const double value = column != derived.end() ? column->second : spread_at(values[k], id).mean;
    if (!std::isfinite(value) || (c.min && value < *c.min) || (c.max && value > *c.max)) {
      return false;
    }
  }
  return true;
}

/// One-sided p-value that `better` truly beats `reference` by `difference` > 0.
double p_value(const ReplicateSpread& better, const ReplicateSpread& reference, double difference,
               double run_variance) {
  if (better.n >= 2 && reference.n >= 2 && better.se + reference.se > 0.0) {
    const double a = better.se * better.se;
    const double b = reference.se * reference.se;
    const double degrees =
        (a + b) * (a + b) / (a * a / (better.n - 1.0) + b * b / (reference.n - 1.0));
    return gsl_cdf_tdist_Q(difference / std::sqrt(a + b), degrees);
  }
  if (run_variance > 0.0) {
    const double variance = run_variance / better.n + run_variance / reference.n;
    return gsl_cdf_ugaussian_Q(difference / std::sqrt(variance));
  }
  return NAN;
}

}  // namespace

std::optional<nlohmann::json> better_point_run(const config::Config& config,
                                               const AnalysisSettings& settings, const Plan& plan,
                                               const ResponseFits& fits, int verification,
                                               const Records& records) {
  const std::map<int, std::vector<double>> values =
      values_by_point(records, response_index(*settings.objective));
  const ReplicateSpread reference = spread_at(values, verification);
  if (reference.n == 0) return std::nullopt;
  const double sign = settings.sense == optimizer::Sense::minimise ? 1.0 : -1.0;
  const ConstraintValues constrained = constraint_values(settings, records);
  std::optional<int> best;
  double best_difference = 0.0;
  for (const auto& [id, point_values] : values) {
    if (plan.origins[static_cast<std::size_t>(id - 1)].kind == PointKind::verification) continue;
    const double difference = sign * (reference.mean - spread_of(point_values).mean);
    if (difference <= best_difference || !feasible(config, settings, plan, constrained, id))
      continue;
    best = id;
    best_difference = difference;
  }
  if (!best) return std::nullopt;
  const ResponseModel* model = fits.find(*settings.objective);
  const double run_variance =
      model == nullptr ? 0.0 : model->model->predict(plan.values.row(*best - 1)).noise_variance;
  const ReplicateSpread better = spread_at(values, *best);
  const double p = p_value(better, reference, best_difference, run_variance);
  nlohmann::json point = nlohmann::json::object();
  for (std::size_t j = 0; j < plan.factors.size(); ++j) {
    point[plan.factors[j].key] = plan.values(*best - 1, static_cast<Eigen::Index>(j));
  }
  return nlohmann::json{{"id", *best},
                        {"point", point},
                        {"mean", better.mean},
                        {"se", std::isfinite(better.se) ? nlohmann::json(better.se) : nullptr},
                        {"n", better.n},
                        {"verification_mean", reference.mean},
                        {"p_value", std::isfinite(p) ? nlohmann::json(p) : nullptr},
                        {"significant", std::isfinite(p) && p < kBetterPointLevel}};
}

}  // namespace dmls::campaign
