#include "campaign/analyse/campaign_analysis.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "campaign/analyse/campaign_front.hpp"
#include "campaign/analyse/campaign_optimum.hpp"
#include "campaign/analyse/refinement.hpp"
#include "campaign/analyse/sensitivity_tables.hpp"
#include "campaign/analyse/surrogate_tables.hpp"
#include "campaign/plan/campaign_settings.hpp"
#include "campaign/plan/responses.hpp"
#include "optimizer/optimum_interval.hpp"
#include "reports/analysis_files.hpp"
#include "reports/answer.hpp"

namespace dmls::campaign {

namespace {

bool has_round(const Plan& plan, int round) {
  return std::any_of(plan.origins.begin(), plan.origins.end(), [round](const PointOrigin& o) {
    return o.kind == PointKind::refinement && o.round == round;
  });
}

/// The id of a verification point already at `point`, if any.
std::optional<int> stored_verification(const Plan& plan, const Eigen::VectorXd& point) {
  for (Eigen::Index i = 0; i < plan.values.rows(); ++i) {
    if (plan.origins[static_cast<std::size_t>(i)].kind != PointKind::verification) continue;
    if (plan.values.row(i) == point.transpose()) return static_cast<int>(i) + 1;
  }
  return std::nullopt;
}

void refine(const config::Config& config, const AnalysisSettings& settings, Plan& plan,
            const Records& records, const RunAddedPoints& run_added) {
  for (int round = 1; round <= settings.rounds; ++round) {
    if (has_round(plan, round)) continue;
    const ResponseFits fits = fit_responses(config, settings, plan, records);
    const CampaignProblem problem = make_problem(config, settings, plan, fits);
    const std::size_t objective = response_index(*settings.objective);
    const auto batch =
        propose_refinement(settings, problem, response_data(plan, records, objective),
                           failed_points(plan, records, objective));
    if (!batch) return;
    const int first = plan.add(*batch, {PointKind::refinement, round});
    spdlog::info("refinement round {} of {}: points {} to {}", round, settings.rounds, first,
                 first + static_cast<int>(batch->rows()) - 1);
    run_added(first, static_cast<int>(batch->rows()));
  }
}

/// Writes a table into the store's analysis folder. Stores written before 2026-12-23 kept these
/// tables in their root: a copy there is removed, so a resumed campaign tidies its old store.
void write_analysis_file(const CampaignStore& store, const std::string& name,
                         const std::string& text) {
  store.write_file(reports::analysis_file({}, name), text);
  store.remove_file(name);
}

std::string csv_text(const csv::CsvTable& table) {
  std::ostringstream text;
  table.write(text);
  return text.str();
}

/// The number of bootstrap resamples of the optimum's interval: 200 resolve the 2.5 and 97.5 %
/// quantiles to about a percent of the range and take seconds (optimum_interval.hpp).
constexpr int kIntervalResamples = 200;
constexpr double kIntervalLevel = 0.95;

std::string unit_of(const Plan& plan, const std::string& key) {
  for (const Factor& f : plan.factors) {
    if (f.key == key) return f.unit;
  }
  return "";
}

nlohmann::json interval_json(const Plan& plan, const optimizer::OptimumInterval& interval) {
  nlohmann::json variables = nlohmann::json::object();
  const auto finite = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  for (const optimizer::VariableInterval& i : interval.variables) {
    variables[i.name] = {{"low", finite(i.low)},
                         {"median", finite(i.median)},
                         {"high", finite(i.high)},
                         {"unit", unit_of(plan, i.name)}};
  }
  return {
      {"level", interval.level},
      {"method", "parametric bootstrap of the objective's surrogate, hyperparameters re-estimated"},
      {"resamples", interval.resamples},
      {"infeasible", interval.infeasible},
      {"variables", variables}};
}

/// optimum.json's record: the optimum with its interval and, when it has run, the verification,
/// and the answer composed from them (reports/answer.hpp).
nlohmann::json optimum_record(const config::Config& config, const AnalysisSettings& settings,
                              const Plan& plan, const ResponseFits& fits,
                              const optimizer::OptimisationResult& optimum,
                              const optimizer::OptimumInterval& interval,
                              const std::optional<CampaignFront>& front,
                              std::optional<int> verification, const Records& records) {
  nlohmann::json record =
      optimum_json(config, settings, plan, fits, optimum, verification, records);
  record["interval"] = interval_json(plan, interval);
  if (front) record["trade_off"] = front->record;
  record["answer"] = reports::compose_answer(record).to_json();
  return record;
}

/// Returns the optimum (every factor), through which the surrogate tables are drawn. The answer
/// itself is printed when the run ends (study/cli), after the report.
Eigen::VectorXd optimise_and_verify(const config::Config& config, const AnalysisSettings& settings,
                                    const CampaignProblem& problem, Plan& plan,
                                    const Records& records, const CampaignStore& store,
                                    const ResponseFits& fits, const RunAddedPoints& run_added) {
  const optimizer::OptimisationResult optimum = find_optimum(config, settings, problem);
  const std::shared_ptr<const optimizer::Surrogate>& objective =
      fits.find(*settings.objective)->model;
  const optimizer::OptimumInterval interval =
      optimizer::optimum_interval(*objective, problem.space, settings.sense, problem.constraints,
                                  settings.optimiser, kIntervalResamples, settings.optimiser.seed,
                                  kIntervalLevel, optimizer::refit_anew(objective));
  const std::optional<CampaignFront> front = campaign_front(settings, plan, fits, problem, optimum);
  if (front) {
    write_analysis_file(store, "pareto.csv", csv_text(front->table));
  } else {
    store.remove_file(reports::analysis_file({}, "pareto.csv"));
  }
  std::optional<int> verification;
  if (settings.verify) {
    const Eigen::VectorXd point = verification_point(plan, optimum);
    verification = stored_verification(plan, point);
    if (!verification) {
      verification = plan.add(point.transpose(), {PointKind::verification, 0});
      // Where the run goes while the verification runs: the settings as the answer states them.
      const reports::Answer predicted = reports::compose_answer(optimum_record(
          config, settings, plan, fits, optimum, interval, front, std::nullopt, records));
      spdlog::info("verifying the optimum at {}: point {}", predicted.statements.front().text,
                   *verification);
      run_added(*verification, 1);
    }
  }
  const nlohmann::json record =
      optimum_record(config, settings, plan, fits, optimum, interval, front, verification, records);
  store.write_file("optimum.json", record.dump(1) + "\n");
  return optimum.point;
}

}  // namespace

void analyse_campaign(const config::Config& config, const AnalysisSettings& settings, Plan& plan,
                      const Records& records, const CampaignStore& store,
                      const RunAddedPoints& run_added) {
  if (settings.objective) refine(config, settings, plan, records, run_added);
  const ResponseFits fits = fit_responses(config, settings, plan, records);
  store.write_file("surrogate.json", surrogates_json(plan, fits).dump(1) + "\n");
  Eigen::VectorXd held = design_centre(factor_space(plan));
  std::vector<optimizer::Constraint> constraints;
  if (settings.objective) {
    const CampaignProblem problem = make_problem(config, settings, plan, fits);
    held = optimise_and_verify(config, settings, problem, plan, records, store, fits, run_added);
    constraints = problem.constraints;
  } else {
    store.remove_file("optimum.json");
    store.remove_file(reports::analysis_file({}, "pareto.csv"));
  }
  const SensitivityTables tables =
      sensitivity_tables(fits, static_cast<unsigned long>(campaign_settings(config).seed));
  write_analysis_file(store, "sensitivity.csv", csv_text(tables.indices));
  write_analysis_file(store, "main_effects.csv", csv_text(tables.main_effects));
  for (const SurrogateTable& t : surrogate_tables(fits, tables.total_indices, held, constraints)) {
    write_analysis_file(store, t.file, csv_text(t.table));
  }
}

}  // namespace dmls::campaign
