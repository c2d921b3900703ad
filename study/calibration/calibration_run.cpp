#include "calibration/calibration_run.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "calibration/calibration_model.hpp"
#include "calibration/calibration_plan.hpp"
#include "campaign/campaign_runner.hpp"
#include "campaign/execute/threaded_executor.hpp"
#include "config/loader.hpp"
#include "csv/csv_reader.hpp"
#include "csv/csv_table.hpp"
#include "csv/text_file.hpp"
#include "optimizer/least_squares.hpp"
#include "optimizer/mcmc.hpp"
#include "optimizer/surrogate_json.hpp"
#include "reports/display_units.hpp"

namespace dmls::calibration {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The normal quantile of a two-sided 95 % interval.
constexpr double kZ95 = 1.959964;
/// Posterior draws pushed through the surrogates for the rows' predictive intervals.
constexpr int kPredictiveDraws = 1000;
/// How far from the best fit towards a point spread over the box each chain starts.
constexpr double kStartSpread = 0.2;
/// A row whose verification lies within this many of its uncertainties of the measurement is
/// reproduced.
constexpr double kReproduced = 2.0;

/// One of the calibration's two campaigns, generated, loaded and run.
struct Phase {
  std::string name;  ///< design, verification
  fs::path store;
  campaign::CampaignOutcome outcome;
};

/// The generated campaign of a phase in a scratch folder, loaded as if it were the calibration
/// file (so relative paths in it resolve as the user wrote them).
config::Config phase_config(const config::Config& config, const std::string& input_text,
                            const CalibrationSettings& settings, const CalibrationPlan& plan,
                            const std::string& name, const Eigen::MatrixXd& points, bool fit,
                            const fs::path& scratch) {
  const fs::path points_file = scratch / (name + "_points.csv");
  write_points(plan, points, points_file);
  const std::string text =
      campaign_text(input_text, settings, plan, settings.name + "-" + name, points_file, fit);
  csv::write_text_atomically(scratch / (name + ".toml"), text);
  return config::parse_input(text, config.source_file(), config.schema());
}

Phase run_phase(const config::Config& campaign_config, const std::string& name,
                const CalibrationOptions& options, const std::function<void()>& before_writing) {
  campaign::RunOptions run;
  run.directory = options.directory / name;
  run.threads = options.threads;
  run.restart = options.restart;
  run.dry_run = options.dry_run;
  run.terminal = options.terminal;
  run.accepted = before_writing;
  campaign::ThreadedExecutor executor(campaign_config, options.threads);
  Phase phase{name, run.directory, campaign::run_campaign(campaign_config, run, executor)};
  if (!options.dry_run && options.campaign_done) options.campaign_done(phase.store);
  return phase;
}

/// The design's surrogate of every observed response. A response the design could not fit (one
/// value at every simulation: the parameters do not move it) ends the calibration, saying why.
std::map<std::string, std::shared_ptr<const optimizer::Surrogate>> read_surrogates(
    const fs::path& store, const CalibrationSettings& settings) {
  std::ifstream in(store / "surrogate.json");
  const json record = json::parse(in);
  std::map<std::string, std::shared_ptr<const optimizer::Surrogate>> models;
  for (const json& r : record.at("responses")) {
    models[r.at("name")] = optimizer::surrogate_from_json(r.at("surrogate"));
  }
  for (const Observation& o : settings.observations) {
    if (models.count(o.response)) continue;
    std::string reason = "it has no surrogate";
    for (const json& skipped : record.at("skipped")) {
      if (skipped.at("name") == o.response) reason = skipped.at("reason");
    }
    throw std::runtime_error(fmt::format(
        "{} observes {}, which the design's simulations could not fit ({}): no parameter in "
        "range moves it, so it cannot calibrate them",
        o.key(), o.response, reason));
  }
  return models;
}

/// Chains' starts: a Latin hypercube of the chains over the box, drawn a fifth of the way from
/// the best fit towards it — apart from each other and from the mode, as the diagnostics need
/// (Gelman et al., BDA3, sec. 11.4), but not out where the surrogates' likelihood is flat and a
/// chain can wander for its whole burn-in.
std::vector<Eigen::VectorXd> chain_starts(const CalibrationSettings& settings,
                                          const Eigen::VectorXd& best,
                                          const CalibrationModel& model) {
  const int k = static_cast<int>(best.size());
  std::mt19937_64 random(settings.seed);
  std::vector<Eigen::VectorXd> starts;
  for (int c = 0; c < settings.chains; ++c) {
    Eigen::VectorXd start(k);
    for (int j = 0; j < k; ++j) {
      const optimizer::Prior& p = settings.parameters[static_cast<std::size_t>(j)].prior;
      const double u = (c + std::uniform_real_distribution<double>(0.0, 1.0)(random)) /
                       static_cast<double>(settings.chains);
      start(j) = best(j) + kStartSpread * (p.lower + u * (p.upper - p.lower) - best(j));
    }
    for (int halving = 0; halving < 30 && !std::isfinite(model.log_posterior(start)); ++halving) {
      start = 0.5 * (start + best);
    }
    starts.push_back(start);
  }
  return starts;
}

/// The mean of each response at each verification point, from its store's points.csv.
std::map<std::pair<std::size_t, std::string>, double> verified_means(const fs::path& store,
                                                                     std::size_t settings) {
  const csv::CsvFile points = csv::CsvFile::read(store / "points.csv");
  std::map<std::pair<std::size_t, std::string>, double> means;
  for (std::size_t r = 0; r < points.rows() && r < settings; ++r) {
    for (const std::string& column : points.header()) {
      if (column.size() > 5 && column.ends_with("_mean")) {
        means[{r, column.substr(0, column.size() - 5)}] = points.number(r, column);
      }
    }
  }
  return means;
}

json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json();
}

json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(number_or_null(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

std::string shown(double value_si, const std::string& unit) {
  return reports::quantity(value_si, unit, 3);
}

}  // namespace

CalibrationOutcome run_calibration(const config::Config& config, const std::string& input_text,
                                   const CalibrationSettings& settings,
                                   const CalibrationOptions& options) {
  const CalibrationPlan plan = make_calibration_plan(config, settings);
  const fs::path scratch =
      fs::temp_directory_path() / fmt::format("dmls-calibration-{}-{}", settings.name, ::getpid());
  fs::create_directories(scratch);
  struct Cleanup {
    fs::path path;
    ~Cleanup() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  } cleanup{scratch};

  CalibrationOutcome outcome;
  const config::Config design = phase_config(config, input_text, settings, plan, "design",
                                             plan.design_points(), true, scratch);
  spdlog::info(
      "calibration {}: {} parameter(s), {} observation(s) at {} setting(s); {} "
      "simulations per setting, {} in all, each on {} bed(s)",
      settings.name, settings.parameters.size(), settings.observations.size(), plan.settings.size(),
      settings.samples, settings.samples * static_cast<int>(plan.settings.size()),
      settings.replicates);
  for (std::size_t s = 0; s < plan.settings.size(); ++s) {
    spdlog::info("  setting {}: {}", s + 1, plan.settings[s].text());
  }
  const Phase designed = run_phase(design, "design", options, [&] {
    if (options.accepted) options.accepted();
  });
  outcome.simulations += designed.outcome.points;
  outcome.failed += designed.outcome.failed;
  if (options.dry_run) return outcome;

  const CalibrationModel model(settings, plan, read_surrogates(designed.store, settings));
  const Eigen::Index k = static_cast<Eigen::Index>(settings.parameters.size());
  Eigen::VectorXd lower(k), upper(k);
  for (Eigen::Index j = 0; j < k; ++j) {
    lower(j) = settings.parameters[static_cast<std::size_t>(j)].prior.lower;
    upper(j) = settings.parameters[static_cast<std::size_t>(j)].prior.upper;
  }
  optimizer::LeastSquaresOptions ls;
  ls.seed = settings.seed;
  const optimizer::LeastSquaresFit fit = optimizer::weighted_least_squares(
      [&model](const Eigen::VectorXd& theta) { return model.residuals(theta); }, lower, upper, ls);

  optimizer::McmcOptions mcmc;
  mcmc.chains = settings.chains;
  mcmc.burn_in = settings.posterior_samples;
  mcmc.samples = settings.posterior_samples;
  mcmc.seed = settings.seed;
  mcmc.lower = lower;
  mcmc.upper = upper;
  // The least-squares covariance, scaled as the adaptation will scale it, starts the proposal
  // near the posterior's shape when the rows identify every parameter (else the box's tenth).
  if (fit.rank == k && fit.sd.allFinite() && (fit.sd.array() > 0.0).all()) {
    mcmc.initial_covariance = (2.38 * 2.38 / static_cast<double>(k)) * fit.covariance;
  }
  const optimizer::McmcResult posterior = optimizer::sample_posterior(
      [&model](const Eigen::VectorXd& theta) { return model.log_posterior(theta); },
      chain_starts(settings, fit.theta, model), mcmc);

  // Every row predicted through the posterior: its draws' means with one run's spread on top.
  std::mt19937_64 random(settings.seed + 1);
  const Eigen::Index draws = posterior.samples.rows();
  const Eigen::Index every = std::max<Eigen::Index>(1, draws / kPredictiveDraws);

  std::optional<Phase> verified;
  if (settings.verify) {
    Eigen::MatrixXd points(static_cast<Eigen::Index>(plan.settings.size()),
                           static_cast<Eigen::Index>(plan.factors.size()));
    for (std::size_t s = 0; s < plan.settings.size(); ++s) {
      points.row(static_cast<Eigen::Index>(s)) = plan.point(fit.theta, s).transpose();
    }
    const config::Config verification =
        phase_config(config, input_text, settings, plan, "verification", points, false, scratch);
    verified = run_phase(verification, "verification", options, [&] {
      // The beds of the design are the verification's too when no parameter makes them.
      const fs::path beds = designed.store / "beds";
      if (fs::exists(beds)) {
        fs::create_directories(options.directory / "verification");
        fs::copy(beds, options.directory / "verification" / "beds",
                 fs::copy_options::recursive | fs::copy_options::skip_existing);
      }
    });
    outcome.simulations += verified->outcome.points;
    outcome.failed += verified->outcome.failed;
  }
  const auto simulated = verified ? verified_means(verified->store, plan.settings.size())
                                  : std::map<std::pair<std::size_t, std::string>, double>{};

  json record = {{"format", "dmls-calibration"}, {"version", 1}, {"name", settings.name}};
  json parameters = json::array();
  const Eigen::VectorXd low = posterior.quantile(0.025), median = posterior.quantile(0.5),
                        high = posterior.quantile(0.975);
  for (Eigen::Index j = 0; j < k; ++j) {
    const Parameter& p = settings.parameters[static_cast<std::size_t>(j)];
    parameters.push_back(
        {{"key", p.key},
         {"unit", p.unit},
         {"min", p.prior.lower},
         {"max", p.prior.upper},
         {"best_fit", fit.theta(j)},
         {"bound", optimizer::to_string(fit.bound_status[static_cast<std::size_t>(j)])},
         {"sd", number_or_null(fit.sd(j))},
         {"interval_95",
          {number_or_null(fit.theta(j) - kZ95 * fit.sd(j)),
           number_or_null(fit.theta(j) + kZ95 * fit.sd(j))}},
         {"posterior",
          {{"mean", posterior.mean(j)},
           {"median", median(j)},
           {"interval_95", {low(j), high(j)}},
           {"ess", posterior.effective_sample_size(j)},
           {"r_hat", posterior.r_hat(j)}}}});
  }
  record["parameters"] = parameters;
  record["fit"] = {{"chi2", fit.chi2},
                   {"dof", fit.dof},
                   {"rank", fit.rank},
                   {"starts_chi2", fit.start_chi2},
                   {"evaluations", fit.evaluations},
                   {"covariance", matrix_json(fit.covariance)},
                   {"correlation", matrix_json(fit.correlation)}};
  record["posterior"] = {{"chains", settings.chains},
                         {"burn_in", mcmc.burn_in},
                         {"samples_per_chain", mcmc.samples},
                         {"acceptance", posterior.acceptance},
                         {"covariance", matrix_json(posterior.covariance)},
                         {"correlation", matrix_json(posterior.correlation)},
                         {"file", "posterior.csv"}};

  json rows = json::array();
  int reproduced = 0, checked = 0;
  std::vector<int> missed;  // fitted rows the fitted model does not reproduce
  for (const Observation& o : settings.observations) {
    const RowPrediction best = model.predict(o, fit.theta);
    std::vector<double> predictive;
    for (Eigen::Index d = 0; d < draws; d += every) {
      const RowPrediction p = model.predict(o, posterior.samples.row(d).transpose());
      predictive.push_back(p.mean + p.sd * std::normal_distribution<double>(0.0, 1.0)(random));
    }
    std::sort(predictive.begin(), predictive.end());
    const auto quantile = [&](double q) {
      return predictive[static_cast<std::size_t>(q * static_cast<double>(predictive.size() - 1))];
    };
    json row = {
        {"row", o.row},
        {"response", o.response},
        {"unit", o.unit},
        {"at", o.at.text()},
        {"measured", o.value},
        {"uncertainty", o.uncertainty},
        {"held_out", o.held_out},
        {"source", o.source},
        {"predicted", best.mean},
        {"predicted_sd", best.sd},
        {"predictive_95", {quantile(0.025), quantile(0.975)}},
        {"standardised_residual", (best.mean - o.value) / std::hypot(o.uncertainty, best.sd)}};
    if (o.reference) row["relative_to"] = o.reference->text();
    if (verified) {
      const double top = simulated.count({plan.index_of(o.at), o.response})
                             ? simulated.at({plan.index_of(o.at), o.response})
                             : NAN;
      const double bottom =
          o.reference && simulated.count({plan.index_of(*o.reference), o.response})
              ? simulated.at({plan.index_of(*o.reference), o.response})
              : 1.0;
      const double value = top / bottom;
      const double in_u = (value - o.value) / o.uncertainty;
      row["verification"] = {{"simulated", number_or_null(value)},
                             {"residual_in_uncertainties", number_or_null(in_u)},
                             {"reproduced", std::abs(in_u) <= kReproduced}};
      ++checked;
      if (std::abs(in_u) <= kReproduced) ++reproduced;
      if (!o.held_out && !(std::abs(in_u) <= kReproduced)) missed.push_back(o.row);
    }
    rows.push_back(row);
  }
  record["observations"] = rows;
  outcome.record = record;

  // posterior.csv: every kept draw, its chain, in SI.
  std::vector<std::string> header{"chain"};
  for (const Parameter& p : settings.parameters) header.push_back(p.key);
  csv::CsvTable table(header);
  for (Eigen::Index d = 0; d < draws; ++d) {
    std::vector<csv::CsvCell> cells{
        static_cast<long long>(d / std::max(posterior.draws_per_chain, 1) + 1)};
    for (Eigen::Index j = 0; j < k; ++j) cells.emplace_back(posterior.samples(d, j));
    table.add_row(std::move(cells));
  }
  table.write(options.directory / "posterior.csv");

  // The answer in words.
  std::vector<std::string>& lines = outcome.answer;
  for (Eigen::Index j = 0; j < k; ++j) {
    const Parameter& p = settings.parameters[static_cast<std::size_t>(j)];
    lines.push_back(
        fmt::format("fitted {} = {} (95 % posterior interval {} to {}; least squares "
                    "± {} sd)",
                    p.key, shown(fit.theta(j), p.unit), shown(low(j), p.unit),
                    shown(high(j), p.unit), shown(fit.sd(j), p.unit)));
  }
  lines.push_back(fmt::format("fit: chi² {:.3g} on {} degree(s) of freedom from {} row(s){}",
                              fit.chi2, fit.dof, model.fitted().size(),
                              fit.rank < k ? fmt::format("; only {} of the {} parameters are "
                                                         "identifiable from these rows",
                                                         fit.rank, k)
                                           : ""));
  for (Eigen::Index a = 0; a < k; ++a) {
    for (Eigen::Index b = a + 1; b < k; ++b) {
      if (std::abs(posterior.correlation(a, b)) < 0.7) continue;
      lines.push_back(fmt::format(
          "warning: {} and {} are correlated in the posterior ({:.2f}): the rows fix a "
          "combination of them better than either",
          settings.parameters[static_cast<std::size_t>(a)].key,
          settings.parameters[static_cast<std::size_t>(b)].key, posterior.correlation(a, b)));
    }
  }
  for (const json& row : rows) {
    std::string line = fmt::format(
        "row {} ({}{}, {}): measured {} ± {}, predicted {} (95 % {} to {})",
        row.at("row").get<int>(), row.at("held_out").get<bool>() ? "held out: " : "",
        row.at("response").get<std::string>(), row.at("at").get<std::string>(),
        shown(row.at("measured"), row.at("unit")), shown(row.at("uncertainty"), row.at("unit")),
        shown(row.at("predicted"), row.at("unit")),
        shown(row.at("predictive_95")[0], row.at("unit")),
        shown(row.at("predictive_95")[1], row.at("unit")));
    if (row.contains("verification")) {
      const json& v = row.at("verification");
      line +=
          fmt::format("; verification {} ({} u: {})",
                      v.at("simulated").is_null() ? std::string("failed")
                                                  : shown(v.at("simulated"), row.at("unit")),
                      v.at("residual_in_uncertainties").is_null()
                          ? std::string("-")
                          : fmt::format("{:+.2g}", v.at("residual_in_uncertainties").get<double>()),
                      v.at("reproduced").get<bool>() ? "reproduced" : "differs");
    }
    lines.push_back(line);
  }
  if (checked > 0) {
    lines.push_back(
        fmt::format("verification: {} of {} rows reproduced within {} of their "
                    "uncertainties at the fitted parameters",
                    reproduced, checked, kReproduced));
  }
  outcome.missed_fitted_rows = missed;
  if (!missed.empty()) {
    lines.push_back(fmt::format(
        "the fitted model does not reproduce row{} {} it was fitted to: the best fit to all "
        "fitted rows misses {} by more than {} uncertainties, so the calibration does not hold "
        "there",
        missed.size() > 1 ? "s" : "", fmt::join(missed, ", "), missed.size() > 1 ? "them" : "it",
        kReproduced));
  }
  const double acceptance_low =
      *std::min_element(posterior.acceptance.begin(), posterior.acceptance.end());
  if (posterior.r_hat.maxCoeff() > 1.05) {
    lines.push_back(
        fmt::format("warning: the chains disagree (R-hat up to {:.3f}): raise "
                    "calibration.posterior_samples",
                    posterior.r_hat.maxCoeff()));
  }
  if (acceptance_low < 0.1) {
    lines.push_back(
        fmt::format("warning: a chain accepted only {:.0f} % of its moves", 100 * acceptance_low));
  }
  outcome.record["answer"] = lines;
  csv::write_text_atomically(options.directory / "calibration.json", outcome.record.dump(1) + "\n");
  return outcome;
}

}  // namespace dmls::calibration
