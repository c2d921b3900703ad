#include "optimizer/pareto_front.hpp"

#include <algorithm>
#include <stdexcept>

namespace dmls::optimizer {

namespace {

/// Points closer than this (relative to their size) are one point.
constexpr double kSamePoint = 1e-9;

bool better(double a, double b, Sense sense) {
  return sense == Sense::minimise ? a < b : a > b;
}

bool no_worse(double a, double b, Sense sense) {
  return sense == Sense::minimise ? a <= b : a >= b;
}

}  // namespace

bool dominates(const FrontPoint& a, const FrontPoint& b, Sense sense, Sense trade_sense) {
  return no_worse(a.objective, b.objective, sense) &&
         no_worse(a.trade_off, b.trade_off, trade_sense) &&
         (better(a.objective, b.objective, sense) || better(a.trade_off, b.trade_off, trade_sense));
}

std::vector<FrontPoint> pareto_front(const SearchSpace& space, const PointFunction& objective,
                                     Sense sense, const TradeOff& trade_off,
                                     const std::vector<Constraint>& constraints, int levels,
                                     const OptimiserSettings& settings) {
  if (levels < 2) throw std::invalid_argument("a Pareto front needs at least two levels");
  if (!trade_off.value) throw std::invalid_argument("the trade-off has no function");
  const OptimisationResult own = optimise(space, objective, sense, constraints, settings);
  const OptimisationResult best_trade =
      optimise(space, trade_off.value, trade_off.sense, constraints, settings);
  if (!own.feasible || !best_trade.feasible) return {};
  const double start = trade_off.value(own.point);
  const double end = best_trade.objective;
  const Relation relation =
      trade_off.sense == Sense::maximise ? Relation::at_least : Relation::at_most;

  std::vector<FrontPoint> found{{own.point, own.objective, start}};
  std::vector<Constraint> with_level = constraints;
  with_level.push_back({trade_off.name + " level", trade_off.value, relation, start});
  for (int k = 1; k < levels; ++k) {
    with_level.back().limit = start + (end - start) * k / (levels - 1);
    const OptimisationResult r = optimise(space, objective, sense, with_level, settings);
    if (!r.feasible) continue;
    found.push_back({r.point, r.objective, trade_off.value(r.point)});
  }

  // Two levels can share one optimum (the level below a kink of the front): kept once.
  const auto same = [](const FrontPoint& a, const FrontPoint& b) {
    return (a.point - b.point).norm() <= kSamePoint * std::max(1.0, b.point.norm());
  };
  std::vector<FrontPoint> front;
  for (const FrontPoint& candidate : found) {
    const bool beaten = std::any_of(found.begin(), found.end(), [&](const FrontPoint& other) {
      return dominates(other, candidate, sense, trade_off.sense);
    });
    const bool repeated = std::any_of(
        front.begin(), front.end(), [&](const FrontPoint& kept) { return same(kept, candidate); });
    if (!beaten && !repeated) front.push_back(candidate);
  }
  std::stable_sort(front.begin(), front.end(), [&](const FrontPoint& a, const FrontPoint& b) {
    return better(b.trade_off, a.trade_off, trade_off.sense);
  });
  return front;
}

}  // namespace dmls::optimizer
