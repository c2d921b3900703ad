#include "optimizer/least_squares.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include "design/design_rng.hpp"
#include "design/latin_hypercube.hpp"
#include "design/sobol_design.hpp"
#include "optimizer/correlation.hpp"
#include "optimizer/nlopt_support.hpp"

namespace dmls::optimizer {
namespace {

void check_inputs(const ResidualFunction& residuals, const Eigen::VectorXd& lower,
                  const Eigen::VectorXd& upper, const LeastSquaresOptions& options) {
  if (!residuals) throw std::invalid_argument("least squares needs a residual function");
  if (lower.size() == 0 || lower.size() != upper.size()) {
    throw std::invalid_argument(
        "least squares needs one lower and one upper bound per parameter: got " +
        std::to_string(lower.size()) + " and " + std::to_string(upper.size()));
  }
  if (!lower.allFinite() || !upper.allFinite() || !(lower.array() < upper.array()).all()) {
    throw std::invalid_argument("least squares needs finite bounds with lower < upper");
  }
  if (options.starts < 1 || options.evaluations_per_start < 1) {
    throw std::invalid_argument("least squares needs at least 1 start and 1 evaluation per start");
  }
  if (!(options.relative_step > 0.0 && options.relative_step < 0.5)) {
    throw std::invalid_argument("the Jacobian's relative step must lie in (0, 0.5)");
  }
  if (!(options.rank_tolerance > 0.0 && options.rank_tolerance < 1.0) ||
      !(options.bound_tolerance > 0.0 && options.bound_tolerance < 1.0)) {
    throw std::invalid_argument("the rank and bound tolerances must lie in (0, 1)");
  }
  if (!options.algorithm.empty() && options.algorithm.rfind("LN_", 0) != 0) {
    throw std::invalid_argument(
        "least squares takes a local derivative-free NLopt algorithm (LN_...), "
        "not '" +
        options.algorithm + "'");
  }
}

/// The residuals as a function of unit-cube coordinates, counted and checked.
class CubeResiduals {
 public:
  CubeResiduals(const ResidualFunction& residuals, const Eigen::VectorXd& lower,
                const Eigen::VectorXd& upper)
      : residuals_(residuals), lower_(lower), width_(upper - lower) {}

  Eigen::VectorXd theta(const Eigen::VectorXd& u) const { return lower_ + width_.cwiseProduct(u); }
  const Eigen::VectorXd& width() const { return width_; }
  int evaluations() const { return evaluations_; }

  /// r(theta); the first call fixes the number of observations.
  Eigen::VectorXd at(const Eigen::VectorXd& theta) {
    ++evaluations_;
    Eigen::VectorXd r = residuals_(theta);
    if (observations_ < 0) {
      if (r.size() == 0) throw std::invalid_argument("least squares needs at least 1 residual");
      observations_ = r.size();
    }
    if (r.size() != observations_) {
      throw std::invalid_argument("the residual function returned " + std::to_string(r.size()) +
                                  " residuals after " + std::to_string(observations_));
    }
    if (!r.allFinite()) {
      throw std::domain_error(
          "the residual function returned a non-finite residual within the bounds; make the model "
          "return finite values there (or narrow the bounds)");
    }
    return r;
  }

 private:
  const ResidualFunction& residuals_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd width_;
  Eigen::Index observations_ = -1;
  int evaluations_ = 0;
};

/// Unit-cube starts, one per row: the centre, then a Sobol' spread shifted by a seeded random
/// vector modulo 1 (a Cranley-Patterson rotation: as even as the Sobol' points, but the seed
/// moves it). GSL's Sobol' generator stops at 40 dimensions; beyond, a random Latin hypercube.
Eigen::MatrixXd start_points(int starts, int dimension, unsigned long seed) {
  Eigen::MatrixXd points = Eigen::MatrixXd::Constant(starts, dimension, 0.5);
  if (starts == 1) return points;
  if (dimension > design::kSobolMaxFactors) {
    points.bottomRows(starts - 1) = design::random_latin_hypercube(starts - 1, dimension, seed);
    return points;
  }
  const Eigen::MatrixXd sobol = design::sobol_design(starts, dimension);
  design::DesignRng rng(seed);
  Eigen::RowVectorXd shift(dimension);
  for (Eigen::Index j = 0; j < dimension; ++j) shift(j) = rng.uniform();
  for (Eigen::Index i = 1; i < starts; ++i) {
    for (Eigen::Index j = 0; j < dimension; ++j) {
      const double shifted = sobol(i, j) + shift(j);
      points(i, j) = shifted >= 1.0 ? shifted - 1.0 : shifted;
    }
  }
  return points;
}

struct LocalSearch {
  Eigen::VectorXd u{};
  double chi2 = std::numeric_limits<double>::infinity();
};

/// One local search of chi²(u) on [0, 1]^d from `start`.
LocalSearch search_from(CubeResiduals& cube, nlopt::algorithm algorithm, int evaluations,
                        const Eigen::VectorXd& start) {
  const auto dimension = static_cast<unsigned>(start.size());
  // NLopt reports an exception from the objective as a bare forced stop: keep the original.
  std::exception_ptr failure;
  NloptFunction chi2 = [&](const std::vector<double>& u) {
    try {
      return cube.at(cube.theta(Eigen::Map<const Eigen::VectorXd>(u.data(), start.size())))
          .squaredNorm();
    } catch (...) {
      failure = std::current_exception();
      throw nlopt::forced_stop();
    }
  };
  nlopt::opt local(algorithm, dimension);
  local.set_lower_bounds(0.0);
  local.set_upper_bounds(1.0);
  local.set_min_objective(call_nlopt_function, &chi2);
  local.set_maxeval(evaluations);
  // Tight: the fit's digits are reported, and chi² may be 0 for data the model reproduces.
  local.set_xtol_abs(1e-12);
  local.set_ftol_rel(1e-15);
  NloptRun run;
  try {
    run = run_nlopt(local, std::vector<double>(start.data(), start.data() + start.size()));
  } catch (const nlopt::forced_stop&) {
    if (failure) std::rethrow_exception(failure);
    throw;
  }
  LocalSearch found;
  found.u =
      Eigen::Map<const Eigen::VectorXd>(run.x.data(), start.size()).cwiseMax(0.0).cwiseMin(1.0);
  found.chi2 = run.value;
  return found;
}

/// d r / d u_j by central differences, one-sided where a central step would leave [0, 1].
Eigen::MatrixXd cube_jacobian(CubeResiduals& cube, const Eigen::VectorXd& u,
                              const Eigen::VectorXd& r, double step) {
  Eigen::MatrixXd jacobian(r.size(), u.size());
  for (Eigen::Index j = 0; j < u.size(); ++j) {
    Eigen::VectorXd forward = u;
    Eigen::VectorXd backward = u;
    const bool can_step_up = u(j) + step <= 1.0;
    const bool can_step_down = u(j) - step >= 0.0;
    if (can_step_up) forward(j) += step;
    if (can_step_down) backward(j) -= step;
    const Eigen::VectorXd r_forward = can_step_up ? cube.at(cube.theta(forward)) : r;
    const Eigen::VectorXd r_backward = can_step_down ? cube.at(cube.theta(backward)) : r;
    jacobian.col(j) = (r_forward - r_backward) / (forward(j) - backward(j));
  }
  return jacobian;
}

/// Rank, covariance (pseudo-inverse of JᵀJ) and unidentified directions from the SVD of the
/// unit-cube Jacobian, which is free of the parameters' units: a rank decided on J itself would
/// call a parameter of 3e-5 m unidentifiable next to one of 1700 K.
void linearise(const Eigen::MatrixXd& cube_jacobian, const Eigen::VectorXd& width,
               double rank_tolerance, LeastSquaresFit& fit) {
  const Eigen::Index parameters = cube_jacobian.cols();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(cube_jacobian, Eigen::ComputeFullV);
  const Eigen::VectorXd& singular = svd.singularValues();  // decreasing
  const double threshold = rank_tolerance * (singular.size() > 0 ? singular(0) : 0.0);
  fit.rank = 0;
  for (Eigen::Index k = 0; k < singular.size(); ++k) {
    if (singular(k) > threshold) ++fit.rank;
  }
  const Eigen::MatrixXd& v = svd.matrixV();
  Eigen::MatrixXd cube_covariance = Eigen::MatrixXd::Zero(parameters, parameters);
  for (Eigen::Index k = 0; k < fit.rank; ++k) {
    cube_covariance += v.col(k) * v.col(k).transpose() / (singular(k) * singular(k));
  }
  fit.unidentified_directions = v.rightCols(parameters - fit.rank);
  fit.covariance = width.asDiagonal() * cube_covariance * width.asDiagonal();
  fit.sd = fit.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  fit.correlation = correlation_of(fit.covariance);
  if (fit.dof > 0) {
    fit.scaled_covariance = fit.covariance * (fit.chi2 / fit.dof);
    fit.scaled_sd = fit.scaled_covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  }
}

std::vector<BoundStatus> bound_status(const Eigen::VectorXd& u, double tolerance) {
  std::vector<BoundStatus> status;
  for (Eigen::Index j = 0; j < u.size(); ++j) {
    status.push_back(u(j) <= tolerance         ? BoundStatus::lower
                     : u(j) >= 1.0 - tolerance ? BoundStatus::upper
                                               : BoundStatus::interior);
  }
  return status;
}

}  // namespace

LeastSquaresFit weighted_least_squares(const ResidualFunction& residuals,
                                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                       const LeastSquaresOptions& options) {
  check_inputs(residuals, lower, upper, options);
  const nlopt::algorithm algorithm =
      algorithm_from_name(options.algorithm.empty() ? "LN_BOBYQA" : options.algorithm);
  const auto dimension = static_cast<int>(lower.size());
  CubeResiduals cube(residuals, lower, upper);

  LeastSquaresFit fit;
  const Eigen::MatrixXd starts = start_points(options.starts, dimension, options.seed);
  LocalSearch best;
  for (Eigen::Index s = 0; s < starts.rows(); ++s) {
    const LocalSearch found =
        search_from(cube, algorithm, options.evaluations_per_start, starts.row(s).transpose());
    fit.start_chi2.push_back(found.chi2);
    if (found.chi2 < best.chi2) best = found;  // strict: the earliest start wins a tie
  }

  fit.theta = cube.theta(best.u);
  fit.residuals = cube.at(fit.theta);
  fit.chi2 = fit.residuals.squaredNorm();
  fit.dof = static_cast<int>(fit.residuals.size()) - dimension;
  const Eigen::MatrixXd jacobian_u =
      cube_jacobian(cube, best.u, fit.residuals, options.relative_step);
  fit.jacobian = jacobian_u * cube.width().cwiseInverse().asDiagonal();
  linearise(jacobian_u, cube.width(), options.rank_tolerance, fit);
  fit.bound_status = bound_status(best.u, options.bound_tolerance);
  fit.evaluations = cube.evaluations();
  return fit;
}

}  // namespace dmls::optimizer
