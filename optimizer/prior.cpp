#include "optimizer/prior.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace dmls::optimizer {
namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

/// ln √(2π), the normalising constant of a unit normal density.
const double kLogSqrtTwoPi = 0.5 * std::log(2.0 * std::numbers::pi);

double log_normal_density(double value, double mean, double sd) {
  const double z = (value - mean) / sd;
  return -0.5 * z * z - std::log(sd) - kLogSqrtTwoPi;
}

}  // namespace

void check_prior(const Prior& prior) {
  if (!std::isfinite(prior.lower) || !std::isfinite(prior.upper)) {
    throw std::invalid_argument("a prior needs finite bounds");
  }
  if (!(prior.lower < prior.upper)) {
    throw std::invalid_argument("a prior needs lower < upper: got [" + std::to_string(prior.lower) +
                                ", " + std::to_string(prior.upper) + "]");
  }
  if (prior.kind == PriorKind::uniform) return;
  if (!std::isfinite(prior.mean) || !std::isfinite(prior.sd) || !(prior.sd > 0.0)) {
    throw std::invalid_argument("a " + to_string(prior.kind) +
                                " prior needs a finite mean and a finite sd > 0: got mean " +
                                std::to_string(prior.mean) + ", sd " + std::to_string(prior.sd));
  }
  if (prior.kind == PriorKind::lognormal && prior.lower < 0.0) {
    throw std::invalid_argument(
        "a lognormal prior needs lower >= 0 (ln x is undefined below 0): got lower " +
        std::to_string(prior.lower));
  }
}

double log_prior(const Prior& prior, double x) {
  check_prior(prior);
  // Written so that NaN fails the test too.
  if (!(x >= prior.lower && x <= prior.upper)) return kMinusInfinity;
  switch (prior.kind) {
    case PriorKind::uniform:
      return -std::log(prior.upper - prior.lower);
    case PriorKind::normal:
      return log_normal_density(x, prior.mean, prior.sd);
    case PriorKind::lognormal:
      // The density of x vanishes at 0 (lower may be 0).
      if (!(x > 0.0)) return kMinusInfinity;
      return log_normal_density(std::log(x), prior.mean, prior.sd) - std::log(x);
  }
  throw std::logic_error("unhandled prior kind");
}

double log_prior(const std::vector<Prior>& priors, const Eigen::VectorXd& theta) {
  if (static_cast<Eigen::Index>(priors.size()) != theta.size()) {
    throw std::invalid_argument("one prior per parameter: got " + std::to_string(priors.size()) +
                                " priors for " + std::to_string(theta.size()) + " parameters");
  }
  double sum = 0.0;
  for (std::size_t j = 0; j < priors.size(); ++j) {
    const double term = log_prior(priors[j], theta(static_cast<Eigen::Index>(j)));
    // Stop at the first impossible parameter: -inf plus anything is -inf.
    if (term == kMinusInfinity) return kMinusInfinity;
    sum += term;
  }
  return sum;
}

std::string to_string(PriorKind kind) {
  switch (kind) {
    case PriorKind::uniform:
      return "uniform";
    case PriorKind::normal:
      return "normal";
    case PriorKind::lognormal:
      return "lognormal";
  }
  throw std::logic_error("unhandled prior kind");
}

PriorKind prior_kind_from_name(const std::string& name) {
  for (const PriorKind kind : {PriorKind::uniform, PriorKind::normal, PriorKind::lognormal}) {
    if (to_string(kind) == name) return kind;
  }
  throw std::invalid_argument("unknown prior '" + name + "'; use uniform, normal or lognormal");
}

}  // namespace dmls::optimizer
