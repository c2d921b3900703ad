#include "campaign/analyse/campaign_optimum.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "campaign/analyse/better_point.hpp"
#include "campaign/plan/replicates.hpp"
#include "campaign/plan/responses.hpp"
#include "campaign/store/point_means.hpp"

namespace dmls::campaign {

namespace {

using optimizer::Constraint;
using optimizer::Relation;

/// The value of a derived column at a full point, from the campaign's own formula.
optimizer::PointFunction derived_column(const config::Config& config, const Plan& plan,
                                        const std::string& name) {
  return [&config, &plan, name](const Eigen::VectorXd& point) {
    config::Config at = config;
    for (std::size_t j = 0; j < plan.factors.size(); ++j) {
      at.set(plan.factors[j].key, point(static_cast<Eigen::Index>(j)));
    }
    for (const auto& [column, value] : derived_columns(at)) {
      if (column == name) return value;
    }
    throw std::logic_error("no derived column " + name);
  };
}

/// The names of the derived columns (energy density, build rate: exact functions of a point).
std::vector<std::string> derived_names(const config::Config& config, const Plan& plan) {
  std::vector<std::string> names;
  for (const auto& [name, value] : derived_columns(point_config(config, plan, 0))) {
    names.push_back(name);
  }
  return names;
}

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

/// The name of the NLopt constraint of one limit on a response, as optimum.json records it.
std::string limit_name(const std::string& response, Relation relation) {
  return response + (relation == Relation::at_least ? " >= limit" : " <= limit");
}

/// One NLopt constraint per limit: a window [min, max] is two.
void add_limits(const ResponseConstraint& c, const optimizer::PointFunction& value,
                std::vector<Constraint>& out) {
  if (c.min)
    out.push_back({limit_name(c.response, Relation::at_least), value, Relation::at_least, *c.min});
  if (c.max)
    out.push_back({limit_name(c.response, Relation::at_most), value, Relation::at_most, *c.max});
}

/// Each constraint of optimum.json with the response it limits and that response's SI unit, so
/// that a reader can show it in the response's display unit.
void name_constrained_responses(const AnalysisSettings& settings, nlohmann::json& constraints) {
  for (nlohmann::json& c : constraints) {
    for (const ResponseConstraint& limit : settings.constraints) {
      if (c["name"] != limit_name(limit.response, Relation::at_least) &&
          c["name"] != limit_name(limit.response, Relation::at_most)) {
        continue;
      }
      c["response"] = limit.response;
      c["unit"] = find_response(limit.response)->unit;
    }
  }
}

/// The objective's surrogate as the answer judges it: its leave-one-out Q², the points it was
/// fitted to, and the noise of one run against the factors' effect (response_models.hpp).
nlohmann::json objective_model_json(const config::Config& config, const ResponseModel& model) {
  const optimizer::Validation& loo = model.model->leave_one_out();
  nlohmann::json noise = {{"noise_sd", model.noise.summary.noise_sd},
                          {"signal_sd", model.noise.summary.signal_sd},
                          {"distinguishable", model.noise.distinguishable}};
  if (model.noise.anova) noise["anova_p"] = model.noise.anova->p_value;
  return {{"model", model.model->name()},
          {"points", model.model->data().size()},
          {"loo_q2", number_or_null(loo.q2)},
          {"loo_rmse", number_or_null(loo.rmse)},
          {"replicates", read_replicates(config).count},
          {"noise", noise}};
}

const ResponseModel& model_of(const config::Config& config, const ResponseFits& fits,
                              const std::string& response, const std::string& key) {
  const ResponseModel* model = fits.find(response);
  if (model == nullptr) reject_at(config, key, fmt::format("{} has no surrogate", response));
  return *model;
}

/// The verification's record: every replicate's simulation of the optimum, their mean (with its
/// 95 % interval when there are two or more) against the prediction of such a mean.
nlohmann::json verification_json(const AnalysisSettings& settings, const ResponseFits& fits,
                                 const Eigen::VectorXd& point, int id, const Records& records) {
  nlohmann::json record = {{"id", id}};
  std::vector<const PointRecord*> runs, done;
  for (const auto& [key, r] : records) {
    if (key.point != id) continue;
    runs.push_back(&r);
    if (r.ok) done.push_back(&r);
  }
  if (runs.empty()) {
    record["status"] = "pending";
    return record;
  }
  record["status"] = done.empty() ? "failed" : "done";
  record["replicates"] = done.size();
  if (done.empty()) {
    record["error"] = runs.front()->error;
    return record;
  }
  const auto spread = [&](std::size_t k) {
    std::vector<double> values;
    for (const PointRecord* r : done) values.push_back(r->responses[k]);
    return spread_of(values);
  };
  nlohmann::json comparison = nlohmann::json::object();
  for (std::size_t k = 0; k < responses().size(); ++k) {
    const std::string& name = responses()[k].name;
    const ResponseModel* model = fits.find(name);
    if (model == nullptr) continue;
    const optimizer::Prediction p = model->model->predict(point.transpose());
    const ReplicateSpread simulated = spread(k);
    const double sd = simulation_sd(p, std::max(simulated.n, 1))(0);
    comparison[name] = {{"predicted", p.mean(0)},
                        {"sd", sd},
                        {"simulated", number_or_null(simulated.mean)},
                        {"simulated_n", simulated.n},
                        {"simulated_sd", number_or_null(simulated.sd)},
                        {"simulated_interval_95", number_or_null(half_width_95(simulated))},
                        {"difference", number_or_null(simulated.mean - p.mean(0))},
                        {"standardised", number_or_null((simulated.mean - p.mean(0)) / sd)}};
  }
  record["comparison"] = comparison;
  // Whatever the campaign fits: temperatures above the boiling point are none the model can give.
  record["boiled_fraction"] = number_or_null(spread(response_index("boiled_fraction")).mean);
  nlohmann::json constraints = nlohmann::json::array();
  for (const ResponseConstraint& c : settings.constraints) {
    const std::size_t k = response_index(c.response);
    const double value = spread(k).mean;
    const double tolerance = settings.optimiser.tolerance;
    const bool satisfied =
        (!c.min || optimizer::meets(value, optimizer::Relation::at_least, *c.min, tolerance)) &&
        (!c.max || optimizer::meets(value, optimizer::Relation::at_most, *c.max, tolerance));
    constraints.push_back({{"response", c.response},
                           {"simulated", number_or_null(value)},
                           {"min", c.min ? nlohmann::json(*c.min) : nlohmann::json()},
                           {"max", c.max ? nlohmann::json(*c.max) : nlohmann::json()},
                           {"satisfied", satisfied}});
  }
  record["constraints"] = constraints;
  return record;
}

}  // namespace

CampaignProblem make_problem(const config::Config& config, const AnalysisSettings& settings,
                             const Plan& plan, const ResponseFits& fits) {
  std::optional<optimizer::SearchSpace> space;
  try {
    space.emplace(factor_space(plan), settings.variables, settings.fixed, settings.narrowed);
  } catch (const std::invalid_argument& problem) {
    reject_at(config, "optimize.objective", problem.what());
  }
  CampaignProblem problem{*space};
  const ResponseModel& objective =
      model_of(config, fits, *settings.objective, "optimize.objective");
  problem.objective = optimizer::mean_of(objective.model);
  const std::vector<std::string> derived = derived_names(config, plan);
  const auto is_derived = [&](const std::string& name) {
    return std::find(derived.begin(), derived.end(), name) != derived.end();
  };
  const auto on_trade_off = [&](const ResponseConstraint& c) {
    return settings.trade_off && c.response == settings.trade_off->response;
  };
  for (const ResponseConstraint& c : settings.constraints) {
    std::vector<Constraint> limits;
    if (is_derived(c.response)) {
      add_limits(c, derived_column(config, plan, c.response), limits);
      problem.derived_constraints.insert(problem.derived_constraints.end(), limits.begin(),
                                         limits.end());
    } else {
      const ResponseModel& model = model_of(config, fits, c.response, c.key);
      add_limits(c, optimizer::mean_of(model.model), limits);
      for (const Constraint& limit : limits) {
        problem.modelled_constraints.push_back(
            {limit.name, model.model, limit.relation, limit.limit});
      }
      problem.constraints.insert(problem.constraints.end(), limits.begin(), limits.end());
    }
    if (!on_trade_off(c)) {
      problem.front_constraints.insert(problem.front_constraints.end(), limits.begin(),
                                       limits.end());
    }
  }
  problem.constraints.insert(problem.constraints.end(), problem.derived_constraints.begin(),
                             problem.derived_constraints.end());
  if (settings.trade_off) {
    const std::string& name = settings.trade_off->response;
    problem.trade_off =
        is_derived(name)
            ? derived_column(config, plan, name)
            : optimizer::mean_of(model_of(config, fits, name, "optimize.trade_off").model);
  }
  return problem;
}

optimizer::OptimisationResult find_optimum(const config::Config& config,
                                           const AnalysisSettings& settings,
                                           const CampaignProblem& problem) {
  try {
    return optimizer::optimise(problem.space, problem.objective, settings.sense,
                               problem.constraints, settings.optimiser);
  } catch (const std::invalid_argument& failure) {
    reject_at(
        config,
        config.has_value("optimize.algorithm") ? "optimize.algorithm" : "optimize.local_algorithm",
        failure.what());
  }
}

Eigen::VectorXd verification_point(const Plan& plan, const optimizer::OptimisationResult& optimum) {
  Eigen::VectorXd point = optimum.point;
  for (std::size_t j = 0; j < plan.factors.size(); ++j) {
    if (plan.factors[j].integer) {
      point(static_cast<Eigen::Index>(j)) = std::round(point(static_cast<Eigen::Index>(j)));
    }
  }
  return point;
}

nlohmann::json optimum_json(const config::Config& config, const AnalysisSettings& settings,
                            const Plan& plan, const ResponseFits& fits,
                            const optimizer::OptimisationResult& optimum,
                            std::optional<int> verification, const Records& records) {
  nlohmann::json record = optimizer::to_json(optimum);
  const Response& objective = *find_response(*settings.objective);
  record["objective_response"] = {
      {"name", objective.name},
      {"sense", settings.sense == optimizer::Sense::minimise ? "minimize" : "maximize"},
      {"unit", objective.unit},
      {"range", {objective.minimum, number_or_null(objective.maximum)}}};
  for (const Factor& f : plan.factors) record["units"][f.key] = f.unit;
  nlohmann::json on_bound = nlohmann::json::array();
  for (const optimizer::VariableResult& v : optimum.variables) {
    if (v.bound != optimizer::BoundStatus::interior) on_bound.push_back(v.name);
  }
  nlohmann::json active = nlohmann::json::array();
  for (const optimizer::ConstraintResult& c : optimum.constraints) {
    if (c.active) active.push_back(c.name);
  }
  record["on_bound"] = on_bound;
  record["active_constraints"] = active;
  name_constrained_responses(settings, record["constraints"]);
  record["objective_model"] = objective_model_json(config, *fits.find(*settings.objective));
  nlohmann::json predicted = nlohmann::json::object();
  for (const ResponseModel& m : fits.models) {
    const optimizer::Prediction p = m.model->predict(optimum.point.transpose());
    predicted[m.response] = {{"mean", p.mean(0)}, {"sd", simulation_sd(p)(0)}, {"unit", m.unit}};
  }
  record["predicted"] = predicted;
  if (verification) {
    record["verification"] = verification_json(settings, fits, verification_point(plan, optimum),
                                               *verification, records);
    if (const auto better =
            better_point_run(config, settings, plan, fits, *verification, records)) {
      record["better_point_run"] = *better;
    }
  }
  return record;
}

}  // namespace dmls::campaign
