#pragma once
// Efficient global optimisation (EGO): where to simulate next.
//
// Each new point maximises the expected improvement of a kriging model (times the probability
// that constraint models are satisfied); for a model that predicts noise, the augmented expected
// improvement of Huang et al. (2006), which improves on the model's mean rather than on a lucky
// observation and does not re-sample where the mean is already known. Batches for parallel runs
// come from pretending the chosen points are already known — at the model's own prediction (kriging
// believer) or at the best value so far (constant liar) — and choosing again.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "optimizer/optimise.hpp"
#include "optimizer/surrogate.hpp"

namespace dmls::optimizer {

enum class BatchStrategy {
  kriging_believer,  ///< a chosen point's value is the model's mean there
  constant_liar,     ///< a chosen point's value is the best observed so far
};

/// A constraint whose response is modelled: the acquisition is weighted by P(satisfied). It is
/// held fixed while a batch is chosen.
struct FeasibilityModel {
  std::string name{};
  std::shared_ptr<const Surrogate> model{};
  Relation relation = Relation::at_most;
  double limit = 0.0;
};

/// What to propose.
struct BatchRequest {
  SearchSpace space;
  Sense sense = Sense::minimise;
  int size = 1;
  BatchStrategy strategy = BatchStrategy::kriging_believer;
  std::vector<FeasibilityModel> constraints{};
  /// Constraints known exactly (a derived quantity such as an energy density): the acquisition
  /// is maximised subject to them, rather than weighted by a probability.
  std::vector<Constraint> known_constraints{};
  OptimiserSettings search{};  ///< for maximising the acquisition
  /// Points whose evaluation failed (one per row, every factor, factor units; BallExclusion):
  /// nothing is proposed within `failure_radius` of one.
  Eigen::MatrixXd failed{};
  /// The radius of each excluded ball on the unit cube of all factors: a tenth of a factor's
  /// range, so the next proposal is no near twin of a failed point, yet one failure cannot hide
  /// much of the space (a failing region is carved out failure by failure).
  double failure_radius = 0.1;
  /// No point of a batch is proposed closer than this to another point of the batch and, for a
  /// model that predicts noise, to a training point, as a Euclidean distance on the unit cube of
  /// all factors (5 % of a factor's range along one axis): a batch that clusters wastes parallel
  /// runs, and near a simulated point a noisy run adds little beyond a replicate. Training points
  /// are not kept at a distance without noise: there EGO converges by sampling ever closer to the
  /// optimum.
  double min_separation = 0.05;
};

struct Batch {
  Eigen::MatrixXd points{};       ///< one per row, every factor, factor units
  Eigen::VectorXd acquisition{};  ///< EI or AEI (times feasibility) of each when it was chosen
};

/// Fits `fit` to the data and proposes the next batch. When no observed point is predicted
/// feasible, the acquisition is the probability of feasibility alone (find the feasible region
/// first). The acquisition is zero near the request's failed points, so when they cover every
/// promising region the batch's acquisition says the improvement ran out; likewise near the
/// model's points when it predicts noise (min_separation). Throws std::invalid_argument for a
/// batch size below 1, failed points of the wrong width or a negative separation.
Batch propose_batch(const TrainingData& data, const SurrogateFactory& fit,
                    const BatchRequest& request);

/// Options of the EGO loop.
struct EgoOptions {
  SurrogateFactory fit{};  ///< empty: fit_kriging with default options
  BatchStrategy strategy = BatchStrategy::kriging_believer;
  double stop_improvement = 0.0;  ///< stop when a batch's best acquisition is at most this
  OptimiserSettings search{};
};

struct EgoResult {
  TrainingData data;  ///< the initial design and every point added
  Eigen::VectorXd best_point{};
  double best_value = 0.0;
  int rounds = 0;  ///< rounds run (fewer than asked if the improvement ran out)
};

/// Minimises f over the whole factor space: evaluates the initial design (factor units), then
/// `rounds` batches of `batch` points from propose_batch.
EgoResult minimise_by_ego(const PointFunction& f, const FactorSpace& space,
                          const Eigen::MatrixXd& initial_design, int rounds, int batch,
                          const EgoOptions& options = {});

}  // namespace dmls::optimizer
