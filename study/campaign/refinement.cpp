#include "campaign/refinement.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <vector>

#include "optimizer/model_selection.hpp"

namespace dmls::campaign {

Eigen::MatrixXd failed_points(const Plan& plan, const std::map<int, PointRecord>& records,
                              std::size_t response) {
  std::vector<Eigen::Index> rows;
  for (const auto& [id, record] : records) {
    const auto row = static_cast<Eigen::Index>(id - 1);
    if (row >= plan.values.rows()) continue;
    const bool has_value = record.ok && response < record.responses.size() &&
                           std::isfinite(record.responses[response]);
    if (!has_value) rows.push_back(row);
  }
  Eigen::MatrixXd points(static_cast<Eigen::Index>(rows.size()), plan.values.cols());
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    points.row(i) = plan.values.row(rows[static_cast<std::size_t>(i)]);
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
