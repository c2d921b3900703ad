#include "campaign/analyse/refinement.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
#include <vector>

#include "optimizer/model_selection.hpp"

namespace dmls::campaign {

Eigen::MatrixXd failed_points(const Plan& plan, const Records& records, std::size_t response) {
  std::set<int> tried, valued;
  for (const auto& [key, record] : records) {
    if (key.point - 1 >= plan.values.rows()) continue;
    tried.insert(key.point);
    const bool has_value = record.ok && response < record.responses.size() &&
                           std::isfinite(record.responses[response]);
    if (has_value) valued.insert(key.point);
  }
  std::vector<int> failed;
  std::set_difference(tried.begin(), tried.end(), valued.begin(), valued.end(),
                      std::back_inserter(failed));
  Eigen::MatrixXd points(static_cast<Eigen::Index>(failed.size()), plan.values.cols());
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    points.row(i) = plan.values.row(failed[static_cast<std::size_t>(i)] - 1);
  }
  return points;
}

std::optional<Eigen::MatrixXd> propose_refinement(const AnalysisSettings& settings,
                                                  const CampaignProblem& problem,
                                                  const optimizer::TrainingData& objective_data,
                                                  const Eigen::MatrixXd& failed) {
  optimizer::BatchRequest request{problem.space};
  request.sense = settings.sense;
  request.size = settings.batch;
  request.strategy = settings.strategy;
  request.constraints = problem.modelled_constraints;
  request.known_constraints = problem.derived_constraints;
  request.search.seed = settings.optimiser.seed;
  request.failed = failed;
  request.failure_radius = settings.failure_radius;
  if (failed.rows() > 0) {
    spdlog::info("refinement avoids {} point(s) that gave no {}", failed.rows(),
                 *settings.objective);
  }
  const optimizer::Batch batch =
      optimizer::propose_batch(objective_data, optimizer::factory_for(settings.kriging), request);
  const double range = objective_data.y().maxCoeff() - objective_data.y().minCoeff();
  const double best = batch.acquisition.maxCoeff();
  if (best <= settings.improvement_tolerance * range) {
    spdlog::info(
        "refinement stops: the best expected improvement ({:.3g}) is below {:.3g} of "
        "the objective's range ({:.3g})",
        best, settings.improvement_tolerance, range);
    return std::nullopt;
  }
  spdlog::info("refinement: {} new point(s), best expected improvement {:.3g}", batch.points.rows(),
               best);
  return batch.points;
}

}  // namespace dmls::campaign
