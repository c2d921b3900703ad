#pragma once
// A campaign's plan: its factors, its design points, and which powder bed each point needs.
//
// The plan is made from the resolved campaign file before anything runs: the factors
// ([[design.factor]]: any numeric key, with bounds in its unit, linear or log, optionally whole
// numbers), the points of the chosen design in factor units, the derived columns of every point,
// and each point's bed fingerprint. Points whose beds have the same fingerprint share one bed.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "design/design_method.hpp"

namespace dmls::campaign {

struct Factor {
  std::string key;  ///< dotted input key, "laser.power"
  double min = 0.0;
  double max = 0.0;
  bool log_scale = false;
  bool integer = false;
  std::string unit;  ///< SI unit of the key
};

/// Why a point is in the campaign: the design, a round of adaptive refinement (expected
/// improvement), or the verification of a surrogate's optimum.
enum class PointKind { design, refinement, verification };

struct PointOrigin {
  PointKind kind = PointKind::design;
  int round = 0;  ///< the refinement round (1-based); 0 for other kinds
};

/// "design", "refinement", "verification"; and back (throws std::invalid_argument).
std::string to_string(PointKind kind);
PointKind point_kind_from_name(const std::string& name);

struct Plan {
  std::string name;
  std::string method;
  std::vector<Factor> factors;
  Eigen::MatrixXd values;            ///< one point per row, factor units: the design, then added
  std::vector<PointOrigin> origins;  ///< one per row of values
  std::optional<design::SpaceFillingReport> space_filling;

  Eigen::Index design_points() const;
  /// Appends points (rows, factor units) of one kind; returns the 1-based id of the first.
  int add(const Eigen::MatrixXd& points, PointOrigin origin);
};

std::vector<Factor> read_factors(const config::Config& config);

/// How the input asks for its design to be drawn: the method named by design.method (nullptr
/// for points listed in a file, campaign::kListedDesign) and its arguments, for the design and
/// for its extension when a finished campaign is asked for more samples.
struct DesignRequest {
  const design::DesignMethod* method = nullptr;
  int samples = 0;
  std::uint64_t seed = 0;
  design::DesignOptions options;
};
DesignRequest design_request(const config::Config& config);

/// The design of the campaign; throws config::InputError naming the key when the design cannot
/// be made (a sample count the method cannot produce, an unreadable points file, ...).
Plan make_plan(const config::Config& config);

/// Unit-cube points in the factors' units (log-scaled factors by ratio), integer factors rounded:
/// the design's points, and the extra points of an extended design.
Eigen::MatrixXd factor_values(const std::vector<Factor>& factors, const Eigen::MatrixXd& cube);
/// Rounds the columns of integer factors to whole numbers.
void round_integer_factors(const std::vector<Factor>& factors, Eigen::MatrixXd& values);

/// The input of point `row`: the campaign's input with the factors set to the point's values.
config::Config point_config(const config::Config& campaign, const Plan& plan, Eigen::Index row);

/// A fingerprint of everything the powder bed depends on (material, powder, bed, the deposit and
/// recoat stages, the mechanics time step, the seed) and nothing else.
/// Whether the key `name` takes part in making the bed (its value is in the bed fingerprint).
bool makes_the_bed(const config::Config& config, const std::string& name);

std::string bed_fingerprint(const config::Config& config);

/// A fingerprint of everything the results depend on except the design itself: points of two
/// campaigns with the same inputs fingerprint and factor values have the same results.
std::string inputs_fingerprint(const config::Config& config);

/// Names and values of the derived columns of a point (energy density, build rate).
std::vector<std::pair<std::string, double>> derived_columns(const config::Config& point);

}  // namespace dmls::campaign
