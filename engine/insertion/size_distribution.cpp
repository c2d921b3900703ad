#include "size_distribution.hpp"

#include <fmt/format.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "engine/insertion/rng.hpp"

namespace dmls::engine {

namespace {

// A window holding less than this share of a distribution is a unit slip (µm given as m) far more
// often than an intent, so it is refused rather than sampled.
constexpr double kMinWindowProbability = 1e-9;
constexpr double kFractionSumTolerance = 1e-6;

double sphere_volume(double diameter) {
  return std::numbers::pi / 6.0 * diameter * diameter * diameter;
}

[[noreturn]] void invalid(const std::string& message) {
  throw std::invalid_argument("size distribution: " + message);
}

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    invalid(fmt::format("{} must be positive and finite, got {:g}", what, value));
  }
}

// The probability of [lo, hi] under a standard normal, from the tails on the far side of zero:
// for a window in the upper tail, P(lo) and P(hi) are both within an ulp or two of 1 and their
// difference has lost its digits, while Q(lo) - Q(hi) keeps them.
double window_probability(double lo, double hi) {
  if (lo > 0.0) return gsl_cdf_ugaussian_Q(lo) - gsl_cdf_ugaussian_Q(hi);
  return gsl_cdf_ugaussian_P(hi) - gsl_cdf_ugaussian_P(lo);
}

// The window in d, validated, with its lower end kept above zero (a diameter of 0 is no particle).
Truncation positive_bounds(const Truncation& window) {
  if (!(window.min >= 0.0) || std::isnan(window.max)) {
    invalid(
        fmt::format("truncation minimum must be >= 0, got [{:g}, {:g}] m", window.min, window.max));
  }
  if (!(window.min < window.max)) {
    invalid(fmt::format("truncation needs dmin < dmax, got dmin = {:g} m, dmax = {:g} m",
                        window.min, window.max));
  }
  return {std::max(window.min, std::numeric_limits<double>::min()), window.max};
}

void require_window_probability(double probability, const Truncation& window) {
  if (!(probability >= kMinWindowProbability)) {
    invalid(
        fmt::format("truncation window [{:g}, {:g}] m holds only {:g} of the distribution "
                    "(less than {:g}); check the units of dmin and dmax",
                    window.min, window.max, probability, kMinWindowProbability));
  }
}

// z^(k-1) phi(z), the boundary term of the truncated normal moment recursion; zero at +-infinity.
double edge_term(double z, int k) {
  return std::isinf(z) ? 0.0 : std::pow(z, k - 1) * gsl_ran_ugaussian_pdf(z);
}

// E[Z^3] ... E[Z^0] of a standard normal truncated to [lo, hi], by the recursion
// E[Z^k] = (k-1) E[Z^(k-2)] + (lo^(k-1) phi(lo) - hi^(k-1) phi(hi)) / P from integration by parts.
std::array<double, 4> truncated_std_normal_moments(double lo, double hi, double probability) {
  std::array<double, 4> m{1.0, 0.0, 0.0, 0.0};
  for (int k = 1; k <= 3; ++k) {
    const double previous = k >= 2 ? m[k - 2] : 0.0;
    m[k] = (k - 1) * previous + (edge_term(lo, k) - edge_term(hi, k)) / probability;
  }
  return m;
}

}  // namespace

SizeDistribution SizeDistribution::mono(double diameter) {
  require_positive(diameter, "diameter");
  return SizeDistribution(Mono{diameter});
}

SizeDistribution SizeDistribution::normal(double mean, double sd, Truncation window) {
  require_positive(mean, "normal mean diameter");
  require_positive(sd, "normal standard deviation");
  const Truncation bounds = positive_bounds(window);
  const double lo = (window.min - mean) / sd;
  const double hi = (window.max - mean) / sd;
  const double probability = window_probability(lo, hi);
  require_window_probability(probability, window);
  return SizeDistribution(Normal{mean, sd, bounds, {lo, hi, probability}});
}

SizeDistribution SizeDistribution::lognormal(double median, double sigma_ln, Truncation window) {
  require_positive(median, "lognormal median diameter");
  require_positive(sigma_ln, "lognormal sigma of ln d");
  const Truncation bounds = positive_bounds(window);
  const double lo = (std::log(window.min) - std::log(median)) / sigma_ln;
  const double hi = (std::log(window.max) - std::log(median)) / sigma_ln;
  const double probability = window_probability(lo, hi);
  require_window_probability(probability, window);
  return SizeDistribution(Lognormal{median, sigma_ln, bounds, {lo, hi, probability}});
}

SizeDistribution SizeDistribution::table(std::vector<double> diameters,
                                         std::vector<double> mass_fractions) {
  if (diameters.empty()) invalid("table has no diameters");
  if (diameters.size() != mass_fractions.size()) {
    invalid(fmt::format("table has {} diameters but {} mass fractions", diameters.size(),
                        mass_fractions.size()));
  }
  for (const double d : diameters) require_positive(d, "table diameter");
  for (const double w : mass_fractions) {
    if (!(w >= 0.0) || !std::isfinite(w))
      invalid(fmt::format("mass fraction must be >= 0 and finite, got {:g}", w));
  }
  const double sum = std::accumulate(mass_fractions.begin(), mass_fractions.end(), 0.0);
  if (!(std::abs(sum - 1.0) <= kFractionSumTolerance)) {
    invalid(fmt::format("mass fractions sum to {:.9g}, not 1 (within {:g})", sum,
                        kFractionSumTolerance));
  }
  std::vector<double> numbers(diameters.size());
  for (std::size_t k = 0; k < numbers.size(); ++k) {
    numbers[k] = mass_fractions[k] / (diameters[k] * diameters[k] * diameters[k]);
  }
  const double total = std::accumulate(numbers.begin(), numbers.end(), 0.0);
  for (double& n : numbers) n /= total;
  std::vector<double> cumulative(numbers.size());
  std::partial_sum(numbers.begin(), numbers.end(), cumulative.begin());
  cumulative.back() = 1.0;
  return SizeDistribution(Table{std::move(diameters), std::move(numbers), std::move(cumulative)});
}

double SizeDistribution::sample(Rng& rng) const {
  // The inverse CDF is taken from the same tail as window_probability: near 1, P(lo) + u P would
  // round to 1 for u close to 1, and Pinv(1) is +infinity, a real risk for an upper window that
  // is open above.
  const auto inverse = [&](const StdNormalWindow& w) {
    const double u = rng.uniform_open();
    if (w.lo > 0.0) {
      const double q = gsl_cdf_ugaussian_Q(w.hi) + u * w.probability;
      return std::clamp(gsl_cdf_ugaussian_Qinv(q), w.lo, w.hi);
    }
    const double p = gsl_cdf_ugaussian_P(w.lo) + u * w.probability;
    return std::clamp(gsl_cdf_ugaussian_Pinv(p), w.lo, w.hi);
  };
  const auto of_kind = [&](const auto& kind) -> double {
    using K = std::decay_t<decltype(kind)>;
    if constexpr (std::is_same_v<K, Mono>) {
      return kind.diameter;
    } else if constexpr (std::is_same_v<K, Normal>) {
      const double d = kind.mean + kind.sd * inverse(kind.window);
      return std::clamp(d, kind.bounds.min, kind.bounds.max);
    } else if constexpr (std::is_same_v<K, Lognormal>) {
      const double d = kind.median * std::exp(kind.sigma * inverse(kind.window));
      return std::clamp(d, kind.bounds.min, kind.bounds.max);
    } else {
      const double u = rng.uniform(0.0, 1.0);
      const auto k = std::upper_bound(kind.cumulative.begin(), kind.cumulative.end(), u) -
                     kind.cumulative.begin();
      return kind.diameters[static_cast<std::size_t>(k)];
    }
  };
  return std::visit(of_kind, kind_);
}

double SizeDistribution::max_diameter() const {
  const auto of_kind = [](const auto& kind) -> double {
    using K = std::decay_t<decltype(kind)>;
    if constexpr (std::is_same_v<K, Mono>) {
      return kind.diameter;
    } else if constexpr (std::is_same_v<K, Table>) {
      return *std::max_element(kind.diameters.begin(), kind.diameters.end());
    } else {
      return kind.bounds.max;
    }
  };
  return std::visit(of_kind, kind_);
}

double SizeDistribution::mean_volume() const {
  const auto of_kind = [](const auto& kind) -> double {
    using K = std::decay_t<decltype(kind)>;
    if constexpr (std::is_same_v<K, Mono>) {
      return sphere_volume(kind.diameter);
    } else if constexpr (std::is_same_v<K, Normal>) {
      // E[(mean + sd Z)^3] expanded binomially over the truncated moments of Z.
      const auto& w = kind.window;
      const auto m = truncated_std_normal_moments(w.lo, w.hi, w.probability);
      const double mu = kind.mean;
      const double s = kind.sd;
      const double cube =
          mu * mu * mu + 3.0 * mu * mu * s * m[1] + 3.0 * mu * s * s * m[2] + s * s * s * m[3];
      return std::numbers::pi / 6.0 * cube;
    } else if constexpr (std::is_same_v<K, Lognormal>) {
      // E[d^3] = median^3 exp(9 sigma^2 / 2) P(window shifted by -3 sigma) / P(window).
      const auto& w = kind.window;
      const double shift = 3.0 * kind.sigma;
      const double ratio = window_probability(w.lo - shift, w.hi - shift) / w.probability;
      return sphere_volume(kind.median) * std::exp(4.5 * kind.sigma * kind.sigma) * ratio;
    } else {
      double volume = 0.0;
      for (std::size_t k = 0; k < kind.diameters.size(); ++k) {
        volume += kind.number_fractions[k] * sphere_volume(kind.diameters[k]);
      }
      return volume;
    }
  };
  return std::visit(of_kind, kind_);
}

double SizeDistribution::mean_volume_diameter() const {
  return std::cbrt(6.0 * mean_volume() / std::numbers::pi);
}

}  // namespace dmls::engine
