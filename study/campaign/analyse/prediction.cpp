#include "campaign/analyse/prediction.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "config/schema.hpp"
#include "config/units.hpp"
#include "optimizer/surrogate_json.hpp"
#include "optimizer/unit_cube.hpp"

namespace dmls::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_json(const fs::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

struct PointValue {
  double value = 0.0;
  std::string origin{};  ///< "set", "optimum" or "design centre"
};

/// Every factor's default: the optimum's value, or the centre of the design (on the unit cube,
/// so geometric on a log scale).
std::vector<PointValue> defaults(const fs::path& directory, const json& factors) {
  std::vector<PointValue> point;
  const fs::path optimum_file = directory / "optimum.json";
  if (fs::exists(optimum_file)) {
    const json optimum = read_json(optimum_file);
    for (const json& f : factors) {
      point.push_back(
          {optimum.at("point").at(f.at("key").get<std::string>()).get<double>(), "optimum"});
    }
    return point;
  }
  std::vector<optimizer::FactorBounds> bounds;
  for (const json& f : factors) {
    bounds.push_back(
        {f.at("min").get<double>(), f.at("max").get<double>(), f.at("log_scale").get<bool>()});
  }
  const Eigen::MatrixXd centre =
      optimizer::UnitCube(bounds).from_cube(Eigen::MatrixXd::Constant(1, factors.size(), 0.5));
  for (Eigen::Index j = 0; j < centre.cols(); ++j) point.push_back({centre(0, j), "design centre"});
  return point;
}

std::vector<std::string> keys_of(const json& factors) {
  std::vector<std::string> keys;
  for (const json& f : factors) keys.push_back(f.at("key").get<std::string>());
  return keys;
}

void apply(const std::string& assignment, const json& factors, std::vector<PointValue>& point) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos) {
    throw PredictionError(
        fmt::format("--set {}: write KEY=VALUE, e.g. laser.hatch=0.12mm", assignment));
  }
  const std::string key = assignment.substr(0, equals);
  const std::vector<std::string> keys = keys_of(factors);
  const auto it = std::find(keys.begin(), keys.end(), key);
  if (it == keys.end()) {
    const std::string hint = config::nearest_name(key, keys);
    throw PredictionError(
        fmt::format("--set {}: '{}' is not a factor of this campaign{}; the "
                    "factors are {}",
                    assignment, key, hint.empty() ? "" : fmt::format(" (did you mean {}?)", hint),
                    fmt::join(keys, ", ")));
  }
  const json& factor = factors.at(static_cast<std::size_t>(it - keys.begin()));
  try {
    const double value =
        config::quantity_to_si(assignment.substr(equals + 1), factor.at("unit").get<std::string>());
    point[static_cast<std::size_t>(it - keys.begin())] = {value, "set"};
  } catch (const config::UnitError& problem) {
    throw PredictionError(fmt::format("--set {}: {}", assignment, problem.what()));
  }
}

std::string point_lines(const json& factors, const std::vector<PointValue>& point) {
  std::string text = "at\n";
  for (std::size_t j = 0; j < point.size(); ++j) {
    const json& f = factors.at(j);
    const double min = f.at("min").get<double>();
    const double max = f.at("max").get<double>();
    const bool outside = point[j].value < min || point[j].value > max;
    text += fmt::format("  {:<24} {:>12.6g} {:<8} ({}){}\n", f.at("key").get<std::string>(),
                        point[j].value, f.at("unit").get<std::string>(), point[j].origin,
                        outside ? fmt::format("  outside the design range [{:.6g}, {:.6g}]: "
                                              "extrapolated",
                                              min, max)
                                : "");
  }
  return text;
}

}  // namespace

std::string predict_text(const fs::path& directory, const std::vector<std::string>& assignments,
                         const std::optional<std::string>& response) {
  const fs::path file = directory / "surrogate.json";
  if (!fs::exists(file)) {
    throw PredictionError(
        fmt::format("{}: no surrogate.json; run a campaign with a [surrogate] or [optimize] "
                    "section there first",
                    directory.string()));
  }
  const json record = read_json(file);
  const json& factors = record.at("factors");
  std::vector<PointValue> point = defaults(directory, factors);
  for (const std::string& assignment : assignments) apply(assignment, factors, point);
  Eigen::MatrixXd x(1, static_cast<Eigen::Index>(point.size()));
  for (std::size_t j = 0; j < point.size(); ++j)
    x(0, static_cast<Eigen::Index>(j)) = point[j].value;

  std::string table =
      fmt::format("{:<26} {:>14} {:>12} {:<8} {}\n", "response", "mean", "sd", "unit", "model");
  std::vector<std::string> names;
  for (const json& r : record.at("responses")) {
    const std::string name = r.at("name").get<std::string>();
    names.push_back(name);
    if (response && *response != name) continue;
    const auto model = optimizer::surrogate_from_json(r.at("surrogate"));
    const optimizer::Prediction p = model->predict(x);
    table += fmt::format("{:<26} {:>14.6g} {:>12.3g} {:<8} {}\n", name, p.mean(0),
                         std::sqrt(p.sd(0) * p.sd(0) + p.noise_variance),
                         r.at("unit").get<std::string>(), model->name());
  }
  if (response && std::find(names.begin(), names.end(), *response) == names.end()) {
    throw PredictionError(fmt::format("--response {}: no surrogate of '{}' in {}; it has {}",
                                      *response, *response, file.string(), fmt::join(names, ", ")));
  }
  return point_lines(factors, point) + "\n" + table +
         "(sd: the uncertainty of a new simulation around the mean)\n";
}

}  // namespace dmls::campaign
