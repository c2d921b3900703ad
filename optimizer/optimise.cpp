#include "optimizer/optimise.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "optimizer/nlopt_support.hpp"

namespace dmls::optimizer {
namespace {

/// The problem on the unit cube of the variables, as NLopt functions (minimised, c(u) <= 0).
class CubeProblem {
 public:
  CubeProblem(const SearchSpace& space, const PointFunction& objective, Sense sense,
              const std::vector<Constraint>& constraints)
      : space_(space), constraints_(constraints) {
    const double sign = sense == Sense::minimise ? 1.0 : -1.0;
    objective_ = [this, &objective, sign](const std::vector<double>& u) {
      ++evaluations_;
      return sign * objective(point(u));
    };
    for (const Constraint& c : constraints_) {
      if (!c.value) throw std::invalid_argument("constraint '" + c.name + "' has no function");
      const double sign_c = c.relation == Relation::at_most ? 1.0 : -1.0;
      violations_.push_back([this, &c, sign_c](const std::vector<double>& u) {
        return sign_c * (c.value(point(u)) - c.limit);
      });
    }
  }
  CubeProblem(const CubeProblem&) = delete;  // NLopt holds pointers into it
  CubeProblem& operator=(const CubeProblem&) = delete;

  Eigen::VectorXd point(const std::vector<double>& u) const {
    return space_.point(Eigen::Map<const Eigen::VectorXd>(u.data(), space_.dimension()));
  }
  unsigned dimension() const { return static_cast<unsigned>(space_.dimension()); }
  int evaluations() const { return evaluations_; }

  /// Bounds, objective and constraints; an algorithm that cannot take constraints is named.
  void configure(nlopt::opt& optimiser, double tolerance) {
    optimiser.set_lower_bounds(0.0);
    optimiser.set_upper_bounds(1.0);
    optimiser.set_min_objective(call_nlopt_function, &objective_);
    for (std::size_t k = 0; k < violations_.size(); ++k) {
      try {
        optimiser.add_inequality_constraint(call_nlopt_function, &violations_[k],
                                            tolerance * limit_scale(constraints_[k]));
      } catch (const std::invalid_argument&) {
        throw std::invalid_argument(
            "NLopt algorithm " + nlopt_name(optimiser.get_algorithm()) +
            " does not handle inequality constraints; use GN_ISRES (global) and LN_COBYLA (local)");
      }
    }
  }

  std::vector<ConstraintResult> judge(const std::vector<double>& u, double tolerance) const {
    std::vector<ConstraintResult> results;
    for (const Constraint& c : constraints_) {
      const double value = c.value(point(u));
      results.push_back({c.name, value, c.relation, c.limit,
                         meets(value, c.relation, c.limit, tolerance),
                         std::abs(value - c.limit) <= tolerance * limit_scale(c)});
    }
    return results;
  }

 private:
  const SearchSpace& space_;
  const std::vector<Constraint>& constraints_;
  NloptFunction objective_;
  std::vector<NloptFunction> violations_;
  int evaluations_ = 0;
};

struct Algorithms {
  nlopt::algorithm global;
  nlopt::algorithm local;
};

Algorithms choose(const OptimiserSettings& settings, bool constrained) {
  const std::string global = !settings.global_algorithm.empty() ? settings.global_algorithm
                             : constrained                      ? "GN_ISRES"
                                                                : "GN_DIRECT_L";
  const std::string local = !settings.local_algorithm.empty() ? settings.local_algorithm
                            : constrained                     ? "LN_COBYLA"
                                                              : "LN_BOBYQA";
  return {algorithm_from_name(global), algorithm_from_name(local)};
}

bool needs_local_optimiser(nlopt::algorithm algorithm) {
  return algorithm == nlopt::G_MLSL || algorithm == nlopt::G_MLSL_LDS ||
         algorithm == nlopt::AUGLAG || algorithm == nlopt::AUGLAG_EQ;
}

nlopt::opt local_optimiser(nlopt::algorithm algorithm, unsigned dimension, int evaluations) {
  nlopt::opt local(algorithm, dimension);
  local.set_xtol_abs(1e-9);
  local.set_ftol_rel(1e-12);
  local.set_maxeval(evaluations);
  return local;
}

NloptRun global_search(CubeProblem& problem, const Algorithms& algorithms,
                       const OptimiserSettings& settings) {
  nlopt::srand(settings.seed);
  nlopt::opt global(algorithms.global, problem.dimension());
  problem.configure(global, settings.tolerance);
  global.set_maxeval(settings.global_evaluations);
  if (needs_local_optimiser(algorithms.global)) {
    // NLopt gives the inner optimiser the outer one's bounds and objective.
    global.set_local_optimizer(
        local_optimiser(algorithms.local, problem.dimension(), settings.local_evaluations));
  }
  return run_nlopt(global, std::vector<double>(problem.dimension(), 0.5));
}

/// NLopt may return a point a rounding error outside the box, and refuses to start from one.
std::vector<double> clamped(std::vector<double> u) {
  for (double& value : u) value = std::clamp(value, 0.0, 1.0);
  return u;
}

NloptRun local_polish(CubeProblem& problem, const Algorithms& algorithms,
                      const OptimiserSettings& settings, std::vector<double> start) {
  nlopt::opt local =
      local_optimiser(algorithms.local, problem.dimension(), settings.local_evaluations);
  problem.configure(local, settings.tolerance);
  return run_nlopt(local, clamped(std::move(start)));
}

bool all_satisfied(const std::vector<ConstraintResult>& results) {
  return std::all_of(results.begin(), results.end(),
                     [](const ConstraintResult& c) { return c.satisfied; });
}

std::vector<VariableResult> variable_results(const SearchSpace& space, const Eigen::VectorXd& point,
                                             const std::vector<double>& u, double tolerance) {
  std::vector<VariableResult> results;
  for (Eigen::Index k = 0; k < space.dimension(); ++k) {
    const std::string& name = space.variables().factor(k).name;
    const double coordinate = u[static_cast<std::size_t>(k)];
    const BoundStatus bound = coordinate <= tolerance         ? BoundStatus::lower
                              : coordinate >= 1.0 - tolerance ? BoundStatus::upper
                                                              : BoundStatus::interior;
    results.push_back({name, point(space.factors().index_of(name)), bound});
  }
  return results;
}

}  // namespace

OptimisationResult optimise(const SearchSpace& space, const PointFunction& objective, Sense sense,
                            const std::vector<Constraint>& constraints,
                            const OptimiserSettings& settings) {
  if (!objective) throw std::invalid_argument("the optimisation has no objective function");
  const Algorithms algorithms = choose(settings, !constraints.empty());
  CubeProblem problem(space, objective, sense, constraints);
  const NloptRun global = global_search(problem, algorithms, settings);
  const NloptRun local = local_polish(problem, algorithms, settings, global.x);
  // Keep the polish unless it made things worse: feasibility first, then the objective.
  const bool global_feasible = all_satisfied(problem.judge(global.x, settings.tolerance));
  const bool local_feasible = all_satisfied(problem.judge(local.x, settings.tolerance));
  const bool keep_global = (global_feasible && !local_feasible) ||
                           (global_feasible == local_feasible && global.value < local.value);
  const std::vector<double> u = clamped(keep_global ? global.x : local.x);

  OptimisationResult result;
  result.factors = space.factors().names();
  result.point = problem.point(u);
  result.objective = objective(result.point);
  result.constraints = problem.judge(u, settings.tolerance);
  result.feasible = all_satisfied(result.constraints);
  result.variables = variable_results(space, result.point, u, settings.tolerance);
  result.global_algorithm = nlopt_name(algorithms.global);
  result.local_algorithm = nlopt_name(algorithms.local);
  result.evaluations = problem.evaluations();
  return result;
}

std::string to_string(BoundStatus status) {
  switch (status) {
    case BoundStatus::interior:
      return "interior";
    case BoundStatus::lower:
      return "lower";
    case BoundStatus::upper:
      return "upper";
  }
  throw std::logic_error("unhandled bound status");
}

nlohmann::json to_json(const OptimisationResult& result) {
  nlohmann::json record;
  for (std::size_t j = 0; j < result.factors.size(); ++j) {
    record["point"][result.factors[j]] = result.point(static_cast<Eigen::Index>(j));
  }
  record["objective"] = result.objective;
  record["feasible"] = result.feasible;
  record["variables"] = nlohmann::json::array();
  for (const VariableResult& v : result.variables) {
    record["variables"].push_back(
        {{"name", v.name}, {"value", v.value}, {"bound", to_string(v.bound)}});
  }
  record["constraints"] = nlohmann::json::array();
  for (const ConstraintResult& c : result.constraints) {
    record["constraints"].push_back({{"name", c.name},
                                     {"value", c.value},
                                     {"relation", to_string(c.relation)},
                                     {"limit", c.limit},
                                     {"satisfied", c.satisfied},
                                     {"active", c.active}});
  }
  record["algorithms"] = {{"global", result.global_algorithm}, {"local", result.local_algorithm}};
  record["evaluations"] = result.evaluations;
  return record;
}

}  // namespace dmls::optimizer
