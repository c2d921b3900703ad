#include "optimizer/ego.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "optimizer/ball_exclusion.hpp"
#include "optimizer/expected_improvement.hpp"
#include "optimizer/kriging_fit.hpp"

namespace dmls::optimizer {
namespace {

/// +1 when minimising, -1 when maximising: improvement is always sought downwards.
double sign(Sense sense) {
  return sense == Sense::minimise ? 1.0 : -1.0;
}

double feasibility(const Eigen::VectorXd& point, const std::vector<FeasibilityModel>& constraints) {
  double probability = 1.0;
  for (const FeasibilityModel& c : constraints) {
    const Prediction p = c.model->predict(point.transpose());
    probability *= probability_of_feasibility(p.mean(0), p.sd(0), c.relation, c.limit);
  }
  return probability;
}

bool satisfies(const Eigen::VectorXd& point, const std::vector<Constraint>& known) {
  for (const Constraint& c : known) {
    const double value = c.value(point);
    if (c.relation == Relation::at_most ? value > c.limit : value < c.limit) return false;
  }
  return true;
}

/// The training points the constraint models predict feasible and the known constraints allow.
std::vector<Eigen::Index> feasible_rows(const TrainingData& data, const BatchRequest& request) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < data.size(); ++i) {
    const Eigen::VectorXd point = data.x().row(i).transpose();
    if (!satisfies(point, request.known_constraints)) continue;
    if (feasibility(point, request.constraints) < 0.5) continue;
    rows.push_back(i);
  }
  return rows;
}

/// The best (signed) observed value among the rows: what a noise-free model improves on.
std::optional<double> best_observed(const TrainingData& data, const std::vector<Eigen::Index>& rows,
                                    Sense sense) {
  std::optional<double> best;
  for (const Eigen::Index i : rows) {
    const double value = sign(sense) * data.y()(i);
    if (!best || value < *best) best = value;
  }
  return best;
}

/// Huang et al.'s (2006) effective best: the (signed) model mean at the row minimising signed
/// mean + sd. A noisy observation that is best by luck is no target; the mean there, penalised by
/// one sd of its uncertainty (their c = 1), is the value one can rely on having reached.
std::optional<double> effective_best(const Surrogate& model, const std::vector<Eigen::Index>& rows,
                                     Sense sense) {
  if (rows.empty()) return std::nullopt;
  const Prediction p = model.predict(model.data().x());
  std::optional<double> best;
  double best_score = 0.0;
  for (const Eigen::Index i : rows) {
    const double mean = sign(sense) * p.mean(i);
    const double score = mean + p.sd(i);
    if (!best || score < best_score) {
      best = mean;
      best_score = score;
    }
  }
  return best;
}

/// EI (times feasibility) of a noise-free model, or augmented EI when the model predicts noise.
/// Nothing is proposed within the request's min_separation of the batch's earlier points
/// (`chosen`) and, with noise, of the model's training points too.
PointFunction acquisition(const Surrogate& model, const BatchRequest& request,
                          const BallExclusion& failures, const Eigen::MatrixXd& chosen) {
  const TrainingData& data = model.data();
  const double noise_variance = model.predict(data.x().topRows(1)).noise_variance;
  const bool noisy = noise_variance > 0.0;
  const double noise_sd = noisy ? std::sqrt(noise_variance) : 0.0;
  const std::vector<Eigen::Index> rows = feasible_rows(data, request);
  const std::optional<double> best =
      noisy ? effective_best(model, rows, request.sense) : best_observed(data, rows, request.sense);
  // The believer model's data hold the batch's earlier points after the training points.
  const BallExclusion separation(data.space(), noisy ? data.x() : chosen, request.min_separation);
  return [&model, &request, &failures, separation, best, noise_sd](const Eigen::VectorXd& point) {
    if (failures.excludes(point) || separation.excludes(point)) return 0.0;
    const double probability = feasibility(point, request.constraints);
    if (!best) return probability;
    const Prediction p = model.predict(point.transpose());
    return augmented_expected_improvement(sign(request.sense) * p.mean(0), p.sd(0), *best,
                                          noise_sd) *
           probability;
  };
}

/// The value a chosen point is pretended to have while the rest of the batch is chosen.
double pretended_value(const Surrogate& model, const TrainingData& observed,
                       const Eigen::VectorXd& point, const BatchRequest& request) {
  if (request.strategy == BatchStrategy::kriging_believer) return model.mean(point.transpose())(0);
  return request.sense == Sense::minimise ? observed.y().minCoeff() : observed.y().maxCoeff();
}

}  // namespace

Batch propose_batch(const TrainingData& data, const SurrogateFactory& fit,
                    const BatchRequest& request) {
  if (request.size < 1) throw std::invalid_argument("a batch needs at least one point");
  const BallExclusion failures(data.space(), request.failed, request.failure_radius);
  std::unique_ptr<Surrogate> model = fit(data);
  Batch batch{Eigen::MatrixXd(request.size, data.space().dimension()),
              Eigen::VectorXd(request.size)};
  for (int q = 0; q < request.size; ++q) {
    const OptimisationResult chosen =
        optimise(request.space, acquisition(*model, request, failures, batch.points.topRows(q)),
                 Sense::maximise, request.known_constraints, request.search);
    batch.points.row(q) = chosen.point.transpose();
    batch.acquisition(q) = chosen.objective;
    if (q + 1 == request.size) break;
    const Eigen::VectorXd value =
        Eigen::VectorXd::Constant(1, pretended_value(*model, data, chosen.point, request));
    model = model->refit(model->data().with(chosen.point.transpose(), value));
  }
  return batch;
}

EgoResult minimise_by_ego(const PointFunction& f, const FactorSpace& space,
                          const Eigen::MatrixXd& initial_design, int rounds, int batch,
                          const EgoOptions& options) {
  if (rounds < 0 || batch < 1) {
    throw std::invalid_argument("EGO needs rounds >= 0 and a batch of at least one point");
  }
  if (initial_design.cols() != space.dimension()) {
    throw std::invalid_argument("the initial design needs one column per factor");
  }
  const auto evaluate = [&f](const Eigen::MatrixXd& points) {
    Eigen::VectorXd values(points.rows());
    for (Eigen::Index i = 0; i < points.rows(); ++i) values(i) = f(points.row(i).transpose());
    return values;
  };
  const SurrogateFactory fit =
      options.fit ? options.fit : [](const TrainingData& d) -> std::unique_ptr<Surrogate> {
    return fit_kriging(d);
  };
  const BatchRequest request{
      SearchSpace::whole(space), Sense::minimise, batch, options.strategy, {}, {}, options.search};
  EgoResult result{TrainingData(space, initial_design, evaluate(initial_design))};
  for (; result.rounds < rounds; ++result.rounds) {
    const Batch next = propose_batch(result.data, fit, request);
    if (next.acquisition.maxCoeff() <= options.stop_improvement) break;
    result.data = result.data.with(next.points, evaluate(next.points));
  }
  Eigen::Index best = 0;
  result.best_value = result.data.y().minCoeff(&best);
  result.best_point = result.data.x().row(best).transpose();
  return result;
}

}  // namespace dmls::optimizer
