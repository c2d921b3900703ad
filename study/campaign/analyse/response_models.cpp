#include "campaign/analyse/response_models.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "campaign/plan/responses.hpp"
#include "campaign/store/point_means.hpp"
#include "optimizer/polynomial_basis.hpp"

namespace dmls::campaign {

namespace {

/// Why `points` of response `index` are no surface to fit, when they hold one value to a
/// part in 1e9 (a response the source clamps: the Rosenthal field's peak particle temperature
/// is its cap at every point), or nothing.
std::optional<std::string> constant_response(const std::vector<PointSpread>& points,
                                             std::size_t index) {
  if (points.empty()) return std::nullopt;
  double low = INFINITY, high = -INFINITY;
  for (const PointSpread& p : points) {
    low = std::min(low, p.spread.mean);
    high = std::max(high, p.spread.mean);
  }
  constexpr double kConstant = 1e-9;
  if (high - low > kConstant * std::max(std::abs(low), std::abs(high))) return std::nullopt;
  const Response& spec = responses()[index];
  return fmt::format(
      "constant: every point gives {:.6g}{} (within a part in 1e9), so there is "
      "no surface to fit",
      low, spec.unit == "1" ? "" : " " + spec.unit);
}

std::vector<std::string> derived_names(const config::Config& config, const Plan& plan) {
  std::vector<std::string> names;
  for (const auto& [name, value] : derived_columns(point_config(config, plan, 0))) {
    names.push_back(name);
  }
  return names;
}

bool contains(const std::vector<std::string>& list, const std::string& name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

/// The key a required response's fitting problem is reported at.
std::string key_naming(const AnalysisSettings& settings, const std::string& response) {
  if (settings.objective == response) return "optimize.objective";
  for (const ResponseConstraint& c : settings.constraints) {
    if (c.response == response) return c.key;
  }
  return "surrogate.responses";
}

/// The fewest points of any model `surrogate.model` may fit on d factors.
Eigen::Index points_needed(const AnalysisSettings& settings, Eigen::Index factors) {
  using optimizer::PolynomialDegree;
  if (settings.model == "kriging" || settings.model == "auto") {
    return optimizer::PolynomialBasis(settings.kriging.form.trend, factors).size() + 2;
  }
  const PolynomialDegree degree = optimizer::polynomial_degree_from_name(settings.model);
  return optimizer::PolynomialBasis(degree, factors).size() + 2;
}

}  // namespace

const ResponseModel* ResponseFits::find(const std::string& response) const {
  const auto it = std::find_if(models.begin(), models.end(),
                               [&](const ResponseModel& m) { return m.response == response; });
  return it == models.end() ? nullptr : &*it;
}

optimizer::FactorSpace factor_space(const Plan& plan) {
  std::vector<optimizer::Factor> factors;
  for (const Factor& f : plan.factors) factors.push_back({f.key, {f.min, f.max, f.log_scale}});
  return optimizer::FactorSpace(std::move(factors));
}

std::vector<std::string> required_responses(const AnalysisSettings& settings, const Plan& plan,
                                            const config::Config& config) {
  std::vector<std::string> names = settings.responses;
  const auto add = [&](const std::string& name) {
    if (!contains(names, name)) names.push_back(name);
  };
  if (settings.objective) add(*settings.objective);
  const std::vector<std::string> derived = derived_names(config, plan);
  for (const ResponseConstraint& c : settings.constraints) {
    if (!contains(derived, c.response)) add(c.response);
  }
  return names;
}

void check_design_size(const config::Config& config, const AnalysisSettings& settings,
                       const Plan& plan) {
  const auto factors = static_cast<Eigen::Index>(plan.factors.size());
  const Eigen::Index needed = points_needed(settings, factors);
  if (plan.design_points() >= needed) return;
  reject_at(config, "surrogate.model",
            fmt::format("the '{}' model of {} factor(s) needs at least {} successful points (one "
                        "per coefficient, one to estimate its error, one to leave out), but the "
                        "design has {}; raise design.samples or choose a smaller model",
                        settings.model, factors, needed, plan.design_points()));
}

std::vector<PointSpread> point_spreads(const Plan& plan, const Records& records,
                                       std::size_t response) {
  std::vector<PointSpread> points;
  for (const auto& [id, values] : values_by_point(records, response)) {
    const auto row = static_cast<Eigen::Index>(id - 1);
    if (row >= plan.values.rows()) continue;
    if (plan.origins[static_cast<std::size_t>(row)].kind == PointKind::verification) continue;
    points.push_back({row, spread_of(values)});
  }
  return points;
}

optimizer::TrainingData response_data(const Plan& plan, const Records& records,
                                      std::size_t response) {
  return training_data(plan, point_spreads(plan, records, response));
}

optimizer::TrainingData training_data(const Plan& plan, const std::vector<PointSpread>& points) {
  if (points.empty()) {
    throw std::invalid_argument("no successful point has a value of this response");
  }
  Eigen::MatrixXd x(static_cast<Eigen::Index>(points.size()), plan.values.cols());
  Eigen::VectorXd y(x.rows());
  Eigen::VectorXd counts(x.rows());
  std::vector<ReplicateSpread> spreads;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const PointSpread& p = points[static_cast<std::size_t>(i)];
    x.row(i) = plan.values.row(p.row);
    y(i) = p.spread.mean;
    counts(i) = p.spread.n;
    spreads.push_back(p.spread);
  }
  const std::optional<Eigen::VectorXd> noise = noise_of_means(spreads);
  if (!noise) return optimizer::TrainingData(factor_space(plan), std::move(x), std::move(y));
  return optimizer::TrainingData(factor_space(plan), std::move(x), std::move(y), *noise,
                                 std::move(counts));
}

std::optional<optimizer::AnovaTest> replicate_anova(const std::vector<PointSpread>& points) {
  Eigen::VectorXd means(static_cast<Eigen::Index>(points.size()));
  Eigen::VectorXd variances(means.size());
  Eigen::VectorXd counts(means.size());
  for (Eigen::Index i = 0; i < means.size(); ++i) {
    const ReplicateSpread& s = points[static_cast<std::size_t>(i)].spread;
    means(i) = s.mean;
    variances(i) = s.n >= 2 ? s.sd * s.sd : 0.0;
    counts(i) = s.n;
  }
  try {
    return optimizer::one_way_anova(means, variances, counts);
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // no replicate, a single point, or no variation at all
  }
}

NoiseVerdict noise_verdict(const optimizer::Surrogate& model,
                           const std::vector<PointSpread>& points) {
  NoiseVerdict v{optimizer::noise_summary(model), replicate_anova(points)};
  v.distinguishable = v.anova ? v.anova->p_value < kEffectLevel : v.summary.distinguishable;
  return v;
}

std::string describe_noise(const std::string& response, const std::string& si_unit,
                           const NoiseVerdict& v) {
  const std::string unit = si_unit == "1" ? "" : " " + si_unit;
  const std::string test =
      v.anova ? fmt::format("one-way ANOVA over the replicates: F = {:.3g}, p = {:.3g}", v.anova->f,
                            v.anova->p_value)
              : fmt::format("model noise sd {:.3g}{} per run", v.summary.noise_sd, unit);
  if (v.distinguishable) {
    return fmt::format("{}: factor effect sd {:.3g}{} against noise sd {:.3g}{} per run ({})",
                       response, v.summary.signal_sd, unit, v.summary.noise_sd, unit, test);
  }
  return fmt::format(
      "{}: the factors' effect (sd {:.3g}{}) is not distinguishable from the noise (sd {:.3g}{} "
      "per run; {}): its surrogate and optimum are not to be trusted; run more replicates "
      "(campaign.replicates) or a larger bed",
      response, v.summary.signal_sd, unit, v.summary.noise_sd, unit, test);
}

ResponseFits fit_responses(const config::Config& config, const AnalysisSettings& settings,
                           const Plan& plan, const Records& records) {
  ResponseFits fits;
  for (const auto& [key, record] : records) {
    const bool verification =
        plan.origins[static_cast<std::size_t>(key.point - 1)].kind == PointKind::verification;
    const auto add = [](std::vector<int>& ids, int id) {
      if (ids.empty() || ids.back() != id) ids.push_back(id);
    };
    if (!record.ok) add(fits.failed, key.point);
    if (record.ok && !verification) add(fits.used, key.point);
  }
  if (fits.used.empty()) {
    throw std::runtime_error(
        fmt::format("all {} simulations failed, so no surrogate can be fitted; the error column of "
                    "results.csv says why (fix the inputs, or narrow the factors' bounds)",
                    records.size()));
  }
  const std::vector<std::string> required = required_responses(settings, plan, config);
  const std::vector<std::string> derived = derived_names(config, plan);
  std::vector<std::string> names = required;
  if (settings.responses.empty()) {
    for (const Response& spec : responses()) {
      if (spec.name != "wall_time" && !contains(derived, spec.name)) {
        if (!contains(names, spec.name)) names.push_back(spec.name);
      }
    }
  }
  for (const std::string& name : names) {
    const std::size_t index = response_index(name);
    try {
      const std::vector<PointSpread> points = point_spreads(plan, records, index);
      if (const std::optional<std::string> constant = constant_response(points, index);
          constant && !contains(required, name)) {
        fits.skipped.emplace_back(name, *constant);  // listed, not drawn as a surface
        continue;
      }
      const optimizer::TrainingData data = training_data(plan, points);
      optimizer::Selection selection =
          optimizer::fit_by_name(data, settings.model, settings.kriging);
      const std::string& unit = responses()[index].unit;
      const NoiseVerdict verdict = noise_verdict(*selection.model, points);
      fits.models.push_back(
          {name, unit, std::move(selection.model), std::move(selection.candidates), verdict});
      const ResponseModel& fitted = fits.models.back();
      spdlog::info("surrogate of {}: {} from {} points, leave-one-out RMSE {:.4g}, Q2 {:.3f}", name,
                   fitted.model->name(), data.size(), fitted.model->leave_one_out().rmse,
                   fitted.model->leave_one_out().q2);
      const bool used = contains(required, name);
      spdlog::log(verdict.distinguishable || !used ? spdlog::level::info : spdlog::level::warn,
                  "  {}", describe_noise(name, unit, verdict));
    } catch (const std::invalid_argument& problem) {
      if (contains(required, name)) {
        reject_at(config, key_naming(settings, name),
                  fmt::format("{}: cannot fit a surrogate: {}", name, problem.what()));
      }
      fits.skipped.emplace_back(name, problem.what());
    }
  }
  return fits;
}

Eigen::VectorXd simulation_sd(const optimizer::Prediction& prediction, int replicates) {
  return (prediction.sd.array().square() + prediction.noise_variance / replicates).sqrt();
}

nlohmann::json surrogates_json(const Plan& plan, const ResponseFits& fits) {
  nlohmann::json factors = nlohmann::json::array();
  for (const Factor& f : plan.factors) {
    factors.push_back({{"key", f.key},
                       {"unit", f.unit},
                       {"min", f.min},
                       {"max", f.max},
                       {"log_scale", f.log_scale}});
  }
  nlohmann::json fitted = nlohmann::json::array();
  for (const ResponseModel& m : fits.models) {
    nlohmann::json candidates = nlohmann::json::array();
    for (const optimizer::CandidateFit& c : m.candidates) {
      candidates.push_back(
          {{"model", c.name},
           {"loo_rmse", std::isfinite(c.loo_rmse) ? nlohmann::json(c.loo_rmse) : nlohmann::json()},
           {"failure", c.failure}});
    }
    const auto finite = [](double v) {
      return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
    };
    nlohmann::json noise = {{"noise_sd", m.noise.summary.noise_sd},
                            {"signal_sd", m.noise.summary.signal_sd},
                            {"signal_to_noise", finite(m.noise.summary.ratio)},
                            {"distinguishable", m.noise.distinguishable}};
    if (m.noise.anova) {
      noise["anova"] = {{"f", finite(m.noise.anova->f)},
                        {"between_dof", m.noise.anova->between_dof},
                        {"within_dof", m.noise.anova->within_dof},
                        {"p_value", m.noise.anova->p_value}};
    }
    const Response& spec = responses()[response_index(m.response)];
    fitted.push_back({{"name", m.response},
                      {"unit", m.unit},
                      {"range", {spec.minimum, finite(spec.maximum)}},
                      {"selection", candidates},
                      {"noise", noise},
                      {"surrogate", m.model->to_json()}});
  }
  nlohmann::json skipped = nlohmann::json::array();
  for (const auto& [name, reason] : fits.skipped)
    skipped.push_back({{"name", name}, {"reason", reason}});
  return {{"format", "dmls-campaign-surrogates"},
          {"version", 1},
          {"campaign", plan.name},
          {"factors", factors},
          {"points", {{"used", fits.used}, {"failed", fits.failed}}},
          {"responses", fitted},
          {"skipped", skipped}};
}

}  // namespace dmls::campaign
