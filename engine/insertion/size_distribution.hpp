#pragma once
// Particle size distributions for insertion: what a powder's datasheet gives (a single size, a
// normal or lognormal fit, or a sieve table of mass fractions), as something to draw diameters
// from and to estimate particle counts with.

#include <limits>
#include <utility>
#include <variant>
#include <vector>

namespace dmls::engine {

class Rng;

/// A window [min, max] of diameters [m] a continuous distribution is cut to. Powders are sieved,
/// so a fitted normal or lognormal is only meaningful between the sieve sizes; the defaults mean
/// "not cut" (for the normal, negative diameters are always cut away).
struct Truncation {
  double min = 0.0;
  double max = std::numeric_limits<double>::infinity();
};

/// A distribution of sphere diameters [m]. Built only through the named, validating factories,
/// so a SizeDistribution that exists can always be sampled. Continuous distributions are sampled
/// by the inverse CDF restricted to the truncation window: one uniform draw per diameter, so
/// sampling takes constant time however narrow the window (a rejection loop could run forever).
class SizeDistribution {
 public:
  /// Every particle has the same diameter.
  static SizeDistribution mono(double diameter);
  /// Normal in d with the given mean and standard deviation, cut to `window` and to d > 0.
  static SizeDistribution normal(double mean, double sd, Truncation window = {});
  /// Lognormal: ln d is normal with mean ln(median) and standard deviation sigma_ln.
  static SizeDistribution lognormal(double median, double sigma_ln, Truncation window = {});
  /// A sieve table: diameters d_k with MASS fractions w_k (summing to 1). Datasheets give mass
  /// fractions because powders are weighed; at one density a particle's mass grows as d^3, so
  /// the number fraction drawn for class k is proportional to w_k / d_k^3.
  static SizeDistribution table(std::vector<double> diameters, std::vector<double> mass_fractions);

  /// One diameter [m].
  double sample(Rng& rng) const;
  /// The largest diameter that can be drawn [m]; +infinity for an uncut normal or lognormal.
  double max_diameter() const;
  /// The expected particle volume E[pi d^3 / 6] [m^3], exact (closed form) for every kind, for
  /// turning a target mass or solid volume into an expected particle count.
  double mean_volume() const;
  /// The diameter of a sphere of mean_volume() [m]: the powder's representative particle where
  /// a model needs one size (a Rosenthal field's depth, a lattice's spacing, a heated particle).
  double mean_volume_diameter() const;

 private:
  struct Mono {
    double diameter;
  };
  // A standard normal restricted to [lo, hi], with its probability mass; shared by the normal
  // (d = mean + sd z) and the lognormal (d = median exp(sigma z)).
  struct StdNormalWindow {
    double lo;
    double hi;
    double probability;
  };
  // `bounds` is the window in d, kept strictly positive, for clamping rounding at its ends.
  struct Normal {
    double mean;
    double sd;
    Truncation bounds;
    StdNormalWindow window;
  };
  struct Lognormal {
    double median;
    double sigma;
    Truncation bounds;
    StdNormalWindow window;
  };
  struct Table {
    std::vector<double> diameters;
    std::vector<double> number_fractions;
    std::vector<double> cumulative;  // running sum of number_fractions; the last is exactly 1
  };

  using Kind = std::variant<Mono, Normal, Lognormal, Table>;
  explicit SizeDistribution(Kind kind) : kind_(std::move(kind)) {}
  Kind kind_;
};

}  // namespace dmls::engine
