#include "optimizer/mcmc.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "optimizer/correlation.hpp"
#include "optimizer/mcmc_diagnostics.hpp"

namespace dmls::optimizer {
namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
/// The regulariser of the adapted covariance, as a fraction of the initial one's diagonal: keeps
/// the proposal non-singular while the chain has hardly moved (Haario et al.'s ε I_d, in each
/// parameter's own scale rather than in absolute units).
constexpr double kAdaptationEpsilon = 1e-4;

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// mt19937 takes a 32-bit seed: mixing (seed, chain) first makes neighbouring seeds and chains
/// unrelated streams.
unsigned long chain_seed(unsigned long seed, int chain) {
  const std::uint64_t z = splitmix64(splitmix64(seed) + static_cast<std::uint64_t>(chain));
  return static_cast<unsigned long>((z ^ (z >> 32)) & 0xffffffffULL);
}

using Rng = std::unique_ptr<gsl_rng, void (*)(gsl_rng*)>;

Rng make_rng(unsigned long seed) {
  Rng rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  if (!rng) throw std::bad_alloc();
  gsl_rng_set(rng.get(), seed);
  return rng;
}

bool has_bounds(const McmcOptions& options) {
  return options.lower.size() > 0 || options.upper.size() > 0;
}

bool inside(const McmcOptions& options, const Eigen::VectorXd& x) {
  if (!has_bounds(options)) return true;
  return (x.array() >= options.lower.array()).all() && (x.array() <= options.upper.array()).all();
}

/// NaN (a model that failed) counts as impossible.
double evaluate(const LogDensity& log_density, const Eigen::VectorXd& x) {
  const double value = log_density(x);
  return std::isnan(value) ? kMinusInfinity : value;
}

void check_counts(const std::vector<Eigen::VectorXd>& starts, const McmcOptions& options) {
  if (options.chains < 1 || options.samples < 4 || options.thin < 1 || options.burn_in < 0) {
    throw std::invalid_argument(
        "the sampler needs chains >= 1, samples >= 4, thin >= 1 and burn_in >= 0: got " +
        std::to_string(options.chains) + ", " + std::to_string(options.samples) + ", " +
        std::to_string(options.thin) + ", " + std::to_string(options.burn_in));
  }
  if (starts.size() != static_cast<std::size_t>(options.chains)) {
    throw std::invalid_argument("the sampler needs one start per chain: got " +
                                std::to_string(starts.size()) + " starts for " +
                                std::to_string(options.chains) + " chains");
  }
  const Eigen::Index d = starts.front().size();
  if (d == 0) throw std::invalid_argument("the sampler needs at least 1 parameter");
  for (const Eigen::VectorXd& start : starts) {
    if (start.size() != d) throw std::invalid_argument("every start needs the same dimension");
  }
  const double iterations =
      static_cast<double>(options.burn_in) + static_cast<double>(options.samples) * options.thin;
  if (iterations > std::numeric_limits<int>::max()) {
    throw std::invalid_argument("the sampler's burn_in + samples * thin is too large");
  }
}

void check_bounds(Eigen::Index d, const McmcOptions& options) {
  if (!has_bounds(options)) return;
  if (options.lower.size() != d || options.upper.size() != d) {
    throw std::invalid_argument(
        "the sampler needs one lower and one upper bound per parameter: got " +
        std::to_string(options.lower.size()) + " and " + std::to_string(options.upper.size()) +
        " for " + std::to_string(d) + " parameters");
  }
  if (options.lower.hasNaN() || options.upper.hasNaN() ||
      !(options.lower.array() < options.upper.array()).all()) {
    throw std::invalid_argument("the sampler's bounds need lower < upper");
  }
}

/// The proposal covariance before adaptation, checked.
Eigen::MatrixXd initial_covariance(Eigen::Index d, const McmcOptions& options) {
  if (options.initial_covariance.size() == 0) {
    if (!has_bounds(options)) {
      throw std::invalid_argument(
          "the sampler needs an initial proposal covariance, or bounds to derive one from");
    }
    const Eigen::VectorXd width = options.upper - options.lower;
    if (!width.allFinite()) {
      throw std::invalid_argument(
          "the sampler derives its initial proposal from the box width, which is infinite here: "
          "give an initial covariance");
    }
    return (width / 10.0).array().square().matrix().asDiagonal();
  }
  const Eigen::MatrixXd& c = options.initial_covariance;
  if (c.rows() != d || c.cols() != d) {
    throw std::invalid_argument("the initial proposal covariance must be " + std::to_string(d) +
                                " x " + std::to_string(d));
  }
  if (!c.allFinite() || !c.isApprox(c.transpose(), 1e-12) || c.llt().info() != Eigen::Success) {
    throw std::invalid_argument(
        "the initial proposal covariance must be finite, symmetric and positive definite");
  }
  return c;
}

/// Running mean and sum of squared deviations (Welford), for the adaptive proposal.
class RunningCovariance {
 public:
  explicit RunningCovariance(const Eigen::VectorXd& first)
      : mean_(first), squares_(Eigen::MatrixXd::Zero(first.size(), first.size())) {}
  void add(const Eigen::VectorXd& x) {
    ++count_;
    const Eigen::VectorXd before = x - mean_;
    mean_ += before / static_cast<double>(count_);
    squares_ += before * (x - mean_).transpose();
  }
  /// Divisor count - 1, as Haario et al.'s empirical covariance.
  /// Symmetrised: the rank-one updates are symmetric only up to round-off.
  Eigen::MatrixXd covariance() const {
    return (squares_ + squares_.transpose()) / (2.0 * static_cast<double>(count_ - 1));
  }

 private:
  Eigen::VectorXd mean_;
  Eigen::MatrixXd squares_;
  long count_ = 1;
};

struct Chain {
  Eigen::MatrixXd draws;
  Eigen::VectorXd log_density;
  double acceptance = 0.0;
  Eigen::MatrixXd proposal_covariance;
};

/// One adaptive Metropolis chain from `start` (inside the box, finite density).
Chain run_chain(const LogDensity& log_density, const Eigen::VectorXd& start, double start_density,
                const McmcOptions& options, const Eigen::MatrixXd& initial, int chain) {
  const Eigen::Index d = start.size();
  const Rng rng = make_rng(chain_seed(options.seed, chain));
  const double scale = 2.38 * 2.38 / static_cast<double>(d);
  const Eigen::MatrixXd regulariser =
      kAdaptationEpsilon * Eigen::MatrixXd(initial.diagonal().asDiagonal());
  // Haario et al.'s t0: long enough for a full-rank empirical covariance.
  const int adaptation_start = std::max(options.burn_in / 10, static_cast<int>(d) + 1);
  const int iterations = options.burn_in + options.samples * options.thin;

  Chain result{Eigen::MatrixXd(options.samples, d), Eigen::VectorXd(options.samples), 0.0, initial};
  Eigen::MatrixXd factor = initial.llt().matrixL();
  RunningCovariance history(start);
  Eigen::VectorXd x = start;
  double x_density = start_density;
  Eigen::VectorXd z(d);
  long accepted = 0;
  int kept = 0;
  for (int t = 0; t < iterations; ++t) {
    const bool burning_in = t < options.burn_in;
    // Adapt from the states x_0 ... x_t; the last update, at t = burn_in, is the proposal of the
    // kept chain.
    if (options.burn_in > 0 && t >= adaptation_start && t <= options.burn_in) {
      const Eigen::MatrixXd adapted = scale * (history.covariance() + regulariser);
      const Eigen::LLT<Eigen::MatrixXd> llt(adapted);
      // Round-off can make a nearly singular covariance indefinite: keep the last proposal.
      if (llt.info() == Eigen::Success) {
        factor = llt.matrixL();
        result.proposal_covariance = adapted;
      }
    }
    for (Eigen::Index j = 0; j < d; ++j) z(j) = gsl_ran_ugaussian(rng.get());
    const Eigen::VectorXd proposal = x + factor * z;
    // Drawn whatever happens next, so a rejection outside the box leaves the stream in step.
    const double u = gsl_rng_uniform_pos(rng.get());
    if (inside(options, proposal)) {
      const double proposal_density = evaluate(log_density, proposal);
      if (std::log(u) < proposal_density - x_density) {
        x = proposal;
        x_density = proposal_density;
        if (!burning_in) ++accepted;
      }
    }
    if (burning_in) {
      history.add(x);
    } else if ((t - options.burn_in + 1) % options.thin == 0) {
      result.draws.row(kept) = x.transpose();
      result.log_density(kept) = x_density;
      ++kept;
    }
  }
  result.acceptance = static_cast<double>(accepted) /
                      (static_cast<double>(options.samples) * static_cast<double>(options.thin));
  return result;
}

/// Mean, covariance, correlation and the per-parameter diagnostics of the combined draws.
void summarise(McmcResult& result) {
  const Eigen::MatrixXd& s = result.samples;
  result.mean = s.colwise().mean().transpose();
  const Eigen::MatrixXd centred = s.rowwise() - result.mean.transpose();
  result.covariance = centred.transpose() * centred / static_cast<double>(s.rows() - 1);
  result.correlation = correlation_of(result.covariance);
  const Eigen::Index d = s.cols();
  result.effective_sample_size.resize(d);
  result.r_hat.resize(d);
  for (Eigen::Index j = 0; j < d; ++j) {
    // The parameter's draws as one column per chain: samples holds the chains one after another.
    const Eigen::MatrixXd chains =
        Eigen::Map<const Eigen::MatrixXd>(s.col(j).data(), result.draws_per_chain, result.chains);
    result.effective_sample_size(j) = effective_sample_size(chains);
    result.r_hat(j) = split_r_hat(chains);
  }
}

}  // namespace

Eigen::VectorXd McmcResult::quantile(double p) const {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("a quantile needs p in [0, 1]");
  if (samples.rows() == 0) throw std::invalid_argument("a quantile needs draws");
  Eigen::VectorXd q(samples.cols());
  std::vector<double> sorted(static_cast<std::size_t>(samples.rows()));
  for (Eigen::Index j = 0; j < samples.cols(); ++j) {
    for (Eigen::Index i = 0; i < samples.rows(); ++i)
      sorted[static_cast<std::size_t>(i)] = samples(i, j);
    std::sort(sorted.begin(), sorted.end());
    const double h = p * static_cast<double>(sorted.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(h));
    const std::size_t above = std::min(below + 1, sorted.size() - 1);
    q(j) = sorted[below] + (h - static_cast<double>(below)) * (sorted[above] - sorted[below]);
  }
  return q;
}

McmcResult sample_posterior(const LogDensity& log_density,
                            const std::vector<Eigen::VectorXd>& starts,
                            const McmcOptions& options) {
  if (!log_density) throw std::invalid_argument("the sampler needs a log density");
  if (starts.empty()) throw std::invalid_argument("the sampler needs at least 1 start");
  check_counts(starts, options);
  const Eigen::Index d = starts.front().size();
  check_bounds(d, options);
  const Eigen::MatrixXd initial = initial_covariance(d, options);
  std::vector<double> start_density;
  for (std::size_t c = 0; c < starts.size(); ++c) {
    if (!starts[c].allFinite() || !inside(options, starts[c])) {
      throw std::invalid_argument("start " + std::to_string(c) + " is outside the bounds");
    }
    start_density.push_back(evaluate(log_density, starts[c]));
    if (start_density.back() == kMinusInfinity) {
      throw std::invalid_argument(
          "start " + std::to_string(c) +
          " has density 0 (log density -infinity): start inside the support");
    }
  }

  McmcResult result;
  result.chains = options.chains;
  result.draws_per_chain = options.samples;
  result.samples.resize(static_cast<Eigen::Index>(options.chains) * options.samples, d);
  result.log_density.resize(result.samples.rows());
  for (int c = 0; c < options.chains; ++c) {
    const auto index = static_cast<std::size_t>(c);
    Chain chain = run_chain(log_density, starts[index], start_density[index], options, initial, c);
    result.samples.middleRows(static_cast<Eigen::Index>(c) * options.samples, options.samples) =
        chain.draws;
    result.log_density.segment(static_cast<Eigen::Index>(c) * options.samples, options.samples) =
        chain.log_density;
    result.acceptance.push_back(chain.acceptance);
    result.proposal_covariance.push_back(std::move(chain.proposal_covariance));
  }
  summarise(result);
  return result;
}

}  // namespace dmls::optimizer
