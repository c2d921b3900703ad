#pragma once
// The trade-off between two goals on the surrogates: the Pareto front by epsilon constraints.
//
// "The most uniform bed" and "the fastest build" pull apart: a wider hatch builds faster and
// heats less evenly. One optimum hides what the other goal costs; the front shows it. Each point
// of the front is the best objective with the trade-off held at least as good as a level, the
// levels spread evenly between the trade-off's value at the objective's own optimum and its best
// value (Miettinen, Nonlinear Multiobjective Optimization, 1999, sec. 3.2). Unlike a weighted
// sum, an epsilon constraint also finds the points of a non-convex front.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "optimizer/optimisation_terms.hpp"
#include "optimizer/optimise.hpp"
#include "optimizer/search_space.hpp"

namespace dmls::optimizer {

/// The second goal: a function of the point and which way is better.
struct TradeOff {
  std::string name{};
  PointFunction value{};
  Sense sense = Sense::maximise;
};

struct FrontPoint {
  Eigen::VectorXd point{};  ///< every factor, fixed ones included
  double objective = 0.0;
  double trade_off = 0.0;
};

/// The non-dominated points found, ordered from the objective's optimum (worst trade-off) to the
/// trade-off's best. Levels whose problem has no feasible point, and points another one beats in
/// both goals, are left out. `levels` >= 2. Throws std::invalid_argument as optimise() does, and
/// for fewer than two levels.
std::vector<FrontPoint> pareto_front(const SearchSpace& space, const PointFunction& objective,
                                     Sense sense, const TradeOff& trade_off,
                                     const std::vector<Constraint>& constraints, int levels,
                                     const OptimiserSettings& settings = {});

/// Whether `a` is at least as good as `b` in both goals and better in one.
bool dominates(const FrontPoint& a, const FrontPoint& b, Sense sense, Sense trade_sense);

}  // namespace dmls::optimizer
