#include "campaign_runner.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <set>

#include "campaign/analyse/campaign_analysis.hpp"
#include "campaign/analyse/response_models.hpp"
#include "campaign/execute/campaign_cost.hpp"
#include "campaign/execute/campaign_jobs.hpp"
#include "campaign/execute/interruption.hpp"
#include "campaign/execute/thread_sharing.hpp"
#include "campaign/plan/design_checks.hpp"
#include "campaign/plan/replicates.hpp"
#include "engine/dem_system.hpp"
#include "simulation/run_simulation.hpp"

namespace dmls::campaign {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// "0.19 s", "45 s", "3.2 min", "1.5 h": a duration as a person reads it.
std::string duration_text(double seconds) {
  if (seconds < 10.0) return fmt::format("{:.2g} s", seconds);
  if (seconds < 120.0) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200.0) return fmt::format("{:.1f} min", seconds / 60.0);
  return fmt::format("{:.1f} h", seconds / 3600.0);
}

/// The bed cost of a point's input, or nothing when its bed cannot be set up (a point that
/// cannot run, recorded as failed when it would): an estimate never stops a campaign.
std::optional<BedCost> try_probe(const config::Config& point, int threads) {
  try {
    return probe_bed_cost(point, threads);
  } catch (const std::exception& e) {
    spdlog::debug("no bed estimate: {}", e.what());
    return std::nullopt;
  }
}

/// Extra points, in factor units, for a campaign asked for more samples than it ran: the design
/// method's extension of the stored points; nothing when its design cannot grow (a factorial
/// grid, or listed points, which no method draws).
std::optional<Eigen::MatrixXd> extra_points(const config::Config& c, const Plan& plan,
                                            Eigen::Index stored) {
  const DesignRequest request = design_request(c);
  if (request.method == nullptr) return std::nullopt;
  const std::optional<Eigen::MatrixXd> cube = request.method->extension(
      static_cast<int>(stored), static_cast<int>(plan.values.rows()),
      static_cast<int>(plan.factors.size()), request.seed, request.options);
  if (!cube) return std::nullopt;
  return factor_values(plan.factors, *cube);
}

std::vector<std::string> factor_keys(const Plan& plan) {
  std::vector<std::string> keys;
  for (const Factor& f : plan.factors) keys.push_back(f.key);
  return keys;
}

/// The design read back from a manifest: the stored points, then extra points when the file asks
/// for more samples of a design that can grow.
void continue_design(const config::Config& config, Plan& plan, const nlohmann::json& points) {
  const auto n = static_cast<Eigen::Index>(points.size());
  if (n >= plan.values.rows()) return;
  const std::optional<Eigen::MatrixXd> extra = extra_points(config, plan, n);
  if (!extra) return;
  Eigen::MatrixXd values(plan.values.rows(), plan.values.cols());
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < values.cols(); ++j) {
      values(i, j) = points.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(j));
    }
  }
  values.bottomRows(plan.values.rows() - n) = *extra;
  plan.values = values;
  plan.space_filling.reset();
}

/// The refinement and verification points a previous run added after the design.
void append_added(Plan& plan, const nlohmann::json& added) {
  for (const nlohmann::json& entry : added) {
    const auto values = entry.at("point").get<std::vector<double>>();
    const Eigen::Map<const Eigen::RowVectorXd> point(values.data(),
                                                     static_cast<Eigen::Index>(values.size()));
    plan.add(point, {point_kind_from_name(entry.at("kind")), entry.at("round").get<int>()});
  }
}

}  // namespace

Plan plan_for(const config::Config& config, const fs::path& directory) {
  Plan plan = make_plan(config);
  const fs::path manifest = directory / "manifest.json";
  if (!fs::exists(manifest)) return plan;
  std::ifstream in(manifest);
  const nlohmann::json stored = nlohmann::json::parse(in);
  const auto& points = stored.at("points");
  if (stored.at("method") != plan.method ||
      points.at(0).size() != static_cast<std::size_t>(plan.values.cols())) {
    return plan;  // the store refuses it and says why
  }
  continue_design(config, plan, points);
  // Added points follow the stored design; if the design grew, the store refuses the run.
  if (static_cast<std::size_t>(plan.values.rows()) == points.size()) {
    append_added(plan, stored.value("added", nlohmann::json::array()));
  }
  return plan;
}

namespace {

/// One campaign run: the plan, the store, the records and the progress display; the simulations
/// run on the executor.
class Run {
 public:
  Run(const config::Config& config, const RunOptions& options, PointExecutor& executor)
      : config_(config),
        options_(options),
        executor_(executor),
        // --restart discards the stored points, so the plan must not continue them.
        plan_(options.restart ? make_plan(config) : plan_for(config, options.directory)),
        // A slice naming points the design lacks is refused before the store is touched.
        slice_(options.points ? options.points->ids_within(plan_.design_points())
                              : std::vector<int>{}),
        analysis_(read_analysis_settings(config, factor_keys(plan_))),
        store_(accepted_store()),
        replicates_(read_replicates(config).count) {}

  CampaignOutcome go() {
    records_ = store_.records();
    const std::vector<RecordKey> chosen = runs_of(chosen_points());
    outcome_.points = static_cast<int>(chosen.size());
    std::vector<RecordKey> pending;
    for (const RecordKey& key : chosen) {
      if (records_.count(key) && records_.at(key).ok) continue;
      pending.push_back(key);
    }
    outcome_.reused = outcome_.points - static_cast<int>(pending.size());
    spdlog::info("campaign '{}': {} points{}{}, {} finished before, {} to run", plan_.name,
                 chosen_points().size(),
                 replicates_ > 1 ? fmt::format(" x {} replicates", replicates_) : "",
                 options_.points ? " in the slice " + options_.points->text : "", outcome_.reused,
                 pending.size());
    const bool analyse = analysis_.enabled && !options_.points;
    for (const config::Diagnostic& w : design_warnings(config_, plan_)) {
      spdlog::warn("{}", w.located());
    }
    make_beds(pending);
    run_points(pending);
    if (analyse) {
      analyse_campaign(config_, analysis_, plan_, records_, store_, [this](int first, int count) {
        store_.record_plan(plan_, config_);
        std::vector<int> added(static_cast<std::size_t>(count));
        std::iota(added.begin(), added.end(), first);
        outcome_.points += static_cast<int>(runs_of(added).size());
        const std::vector<RecordKey> runs = runs_of(runnable(added));
        make_beds(runs);
        run_points(runs);
      });
      store_.write_tables(plan_, config_, records_);
    }
    for (const RecordKey& key : runs_of(chosen_points())) {
      if (!records_.count(key)) continue;
      outcome_.done += records_.at(key).ok ? 1 : 0;
      outcome_.failed += records_.at(key).ok ? 0 : 1;
    }
    return outcome_;
  }

 private:
  /// The store, once everything that can refuse the campaign has been checked; nothing is
  /// written before.
  CampaignStore accepted_store() const {
    if (analysis_.enabled && !options_.points) check_design_size(config_, analysis_, plan_);
    design_point_warnings(config_, plan_);  // refuses a point that could not run
    return CampaignStore(options_.directory, plan_, config_, options_.restart, options_.accepted);
  }

  /// Of the points the analysis adds (refinement, verification: chosen inside the design's
  /// bounds, but where no design point may have been), those the checks before a run accept;
  /// the others are recorded as failed with the reason, said once each, and never run.
  std::vector<int> runnable(const std::vector<int>& added) {
    std::vector<int> accepted;
    for (const int id : added) {
      const std::vector<config::Diagnostic> refused =
          check_design_point(config_, plan_, id).refused;
      if (refused.empty()) {
        accepted.push_back(id);
        continue;
      }
      std::string why;
      for (const config::Diagnostic& d : refused) {
        why += (why.empty() ? "" : "; ") + d.key + ": " + d.message;
      }
      spdlog::warn("point {} ({}) cannot run and is recorded as failed: {}", id,
                   point_values(plan_, id), why);
      std::vector<PointRecord> failed;
      for (const RecordKey& key : runs_of({id})) failed.push_back(failed_record(job(key), why));
      for (PointRecord& r : failed) {
        store_.record(r);
        records_[r.key()] = std::move(r);
      }
    }
    return accepted;
  }

  /// The ids this run is about: the slice's, else every point of the plan.
  std::vector<int> chosen_points() const {
    if (options_.points) return slice_;
    std::vector<int> all(static_cast<std::size_t>(plan_.values.rows()));
    std::iota(all.begin(), all.end(), 1);
    return all;
  }

  /// Every replicate of each of `ids`, point by point.
  std::vector<RecordKey> runs_of(const std::vector<int>& ids) const {
    std::vector<RecordKey> runs;
    for (const int id : ids) {
      for (int replicate = 1; replicate <= replicates_; ++replicate) {
        runs.push_back({id, replicate});
      }
    }
    return runs;
  }

  Job job(const RecordKey& key) const {
    Job j{key.point, {}, {}, key.replicate};
    for (std::size_t k = 0; k < plan_.factors.size(); ++k) {
      j.factors.emplace_back(plan_.factors[k].key,
                             plan_.values(key.point - 1, static_cast<Eigen::Index>(k)));
    }
    j.bed = bed_fingerprint(job_config(config_, j));
    return j;
  }

  /// The beds the pending runs need that the store does not hold, one job per fingerprint. A
  /// bed that cannot be made is remembered (not tried again in this run; a resumed run tries it
  /// anew) and its runs are recorded as failed by run_points.
  void make_beds(const std::vector<RecordKey>& pending) {
    std::vector<Job> missing;
    std::set<std::string> seen;
    for (const RecordKey& key : pending) {
      Job bed = job(key);
      if (store_.has_bed(bed.bed) || failed_beds_.count(bed.bed) || !seen.insert(bed.bed).second) {
        continue;
      }
      missing.push_back(std::move(bed));
    }
    if (missing.empty()) return;
    // The estimate --dry-run gives, logged beside what the beds took, so that their ratio on
    // this machine can be checked (campaign.log).
    const Sharing sharing = share(options_.threads, missing.size());
    const std::optional<BedCost> estimate =
        try_probe(job_config(config_, missing.front()), sharing.threads_each);
    if (estimate) {
      spdlog::info("estimated: about {} per bed ({:.3g} particle-steps/s measured now)",
                   duration_text(estimate->seconds), estimate->particle_steps_per_second);
    }
    const auto start = Clock::now();
    const BedFailures failures = executor_.make_beds(store_, missing);
    const double took = seconds_since(start);
    if (estimate) {
      const double rounds =
          std::ceil(static_cast<double>(missing.size()) / static_cast<double>(sharing.workers));
      spdlog::info("{} bed(s) took {} against {} estimated (ratio {:.2f})", missing.size(),
                   duration_text(took), duration_text(estimate->seconds * rounds),
                   took / (estimate->seconds * rounds));
    }
    outcome_.beds_made += static_cast<int>(missing.size() - failures.size());
    for (const auto& [fingerprint, error] : failures) {
      std::vector<std::string> runs;
      for (const RecordKey& key : pending) {
        if (job(key).bed == fingerprint) runs.push_back(describe(key));
      }
      spdlog::error("bed {} could not be made: {}; {} recorded as failed: {}", fingerprint, error,
                    runs.size() == 1 ? "its run is" : fmt::format("its {} runs are", runs.size()),
                    fmt::join(runs, ", "));
      failed_beds_.emplace(fingerprint, error);
    }
    stop_if_asked();  // the beds not begun are not made
  }

  void run_points(const std::vector<RecordKey>& pending) {
    if (pending.empty()) {
      store_.write_tables(plan_, config_, records_);
      return;
    }
    std::vector<Job> jobs;
    std::vector<PointRecord> without_bed;
    for (const RecordKey& key : pending) {
      Job j = job(key);
      const auto failed_bed = failed_beds_.find(j.bed);
      if (failed_bed == failed_beds_.end()) {
        jobs.push_back(std::move(j));
      } else {
        without_bed.push_back(failed_record(j, "its bed could not be made: " + failed_bed->second));
      }
    }
    const auto start = Clock::now();
    std::size_t seen = 0;
    running_.clear();
    const auto keep = [&](std::vector<PointRecord> batch, bool announce) {
      for (PointRecord& r : batch) {
        running_.erase(r.key());
        store_.record(r);
        if (announce) report_point(r);
        records_[r.key()] = std::move(r);
      }
      seen += batch.size();
      store_.write_tables(plan_, config_, records_);
      show_progress(seen, pending.size(), start, true);
    };
    const auto finished = [&](std::vector<PointRecord> batch) { keep(std::move(batch), true); };
    const auto running = [&](const std::map<RecordKey, std::string>& stages) {
      running_ = stages;
      show_progress(seen, pending.size(), start, false);
    };
    // Their bed's failure was said once, in make_beds; not again for each of its runs.
    if (!without_bed.empty()) keep(std::move(without_bed), false);
    executor_.run_points(store_, jobs, finished, running);
    if (options_.terminal) std::cerr << '\n';
    stop_if_asked();
  }

  /// Ends the run with Interrupted when a stop signal came, saying what the store keeps.
  void stop_if_asked() const {
    const int signal = stop_signal();
    if (signal == 0) return;
    std::size_t kept = 0;
    for (const RecordKey& key : runs_of(chosen_points())) kept += records_.count(key);
    throw Interrupted(signal, fmt::format("interrupted: {} of {} simulations are kept in {}; run "
                                          "the same command to resume",
                                          kept, outcome_.points, options_.directory.string()));
  }

  void report_point(const PointRecord& r) {
    if (r.ok) {
      spdlog::log(options_.terminal ? spdlog::level::debug : spdlog::level::info, "{} done in {}",
                  describe(r.key()), duration_text(r.wall_seconds));
    } else {
      spdlog::warn("{} failed: {}", describe(r.key()), r.error);
    }
  }

  /// The progress line: on a terminal redrawn at every call, otherwise logged when points
  /// finished (`finished_now`).
  void show_progress(std::size_t seen, std::size_t expected, Clock::time_point start,
                     bool finished_now) {
    if (!options_.terminal && !finished_now) return;
    int finished = 0, failed = 0;
    for (const RecordKey& key : runs_of(chosen_points())) {
      if (!records_.count(key)) continue;
      ++finished;
      failed += records_.at(key).ok ? 0 : 1;
    }
    const double elapsed = seconds_since(start);
    const std::string eta = seen == 0 ? std::string("?")
                                      : duration_text(elapsed / static_cast<double>(seen) *
                                                      static_cast<double>(expected - seen));
    std::string line =
        fmt::format("{} {}/{} ({} failed)  elapsed {}  ETA {}", replicates_ > 1 ? "runs" : "points",
                    finished, outcome_.points, failed, duration_text(elapsed), eta);
    constexpr std::size_t kShown = 4;  // more would not fit a terminal's line
    std::size_t shown = 0;
    for (const auto& [key, stage] : running_) {
      if (shown++ == kShown) {
        line += fmt::format("  | +{} more", running_.size() - kShown);
        break;
      }
      line += fmt::format("  | {}: {}", describe(key), stage);
    }
    if (options_.terminal) {
      // \x1b[K clears what a longer previous line left.
      std::cerr << '\r' << line << "\x1b[K" << std::flush;
    } else {
      spdlog::info("{}", line);
    }
  }

  const config::Config& config_;
  RunOptions options_;
  PointExecutor& executor_;
  Plan plan_;
  std::vector<int> slice_;
  AnalysisSettings analysis_;
  CampaignStore store_;
  int replicates_ = 1;
  Records records_;
  std::map<RecordKey, std::string> running_;  ///< the running simulations' stages
  BedFailures failed_beds_;                   ///< the beds this run could not make
  CampaignOutcome outcome_;
};

/// The dry run's cost: the beds from a probe of this machine now, the points from the store's
/// earlier points when it holds some, and the total.
void describe_cost(const config::Config& config, const Plan& plan, const RunOptions& options,
                   std::size_t beds, std::size_t runs) {
  // The first point that can run stands for the beds (their particle counts differ little).
  const Sharing bed_sharing = share(options.threads, beds);
  std::optional<BedCost> probed;
  for (Eigen::Index i = 0; beds > 0 && !probed && i < plan.values.rows(); ++i) {
    if (!check_design_point(config, plan, static_cast<int>(i + 1)).refused.empty()) continue;
    probed = try_probe(point_config(config, plan, i), bed_sharing.threads_each);
  }
  const BedCost bed = probed.value_or(BedCost{});
  const double beds_seconds =
      bed.seconds * std::ceil(static_cast<double>(beds) / static_cast<double>(bed_sharing.workers));
  // What the store holds already is not run again.
  const StoredPoints stored = stored_points(options.directory);
  runs -= std::min(runs, stored.done);
  const std::optional<double>& point = stored.median_seconds;
  const double points_seconds = point
                                    ? *point * static_cast<double>(runs) /
                                          static_cast<double>(share(options.threads, runs).workers)
                                    : 0.0;
  std::cout << fmt::format(
      "\nestimated cost on {} thread(s): {}{} for the beds and simulations (the analysis and the "
      "report come on top)\n",
      options.threads, point ? "" : "at least ", duration_text(beds_seconds + points_seconds));
  if (beds > 0 && !probed) {
    std::cout << fmt::format("  {} bed(s): not estimated (no design point's bed can be set up)\n",
                             beds);
  } else if (beds > 0) {
    std::cout << fmt::format(
        "  {} bed(s), about {} each on {} thread(s): {:.3g} particles x {:.3g} steps at {:.3g} "
        "particle-steps/s, measured now by a {:.1f} s probe of this machine\n",
        beds, duration_text(bed.seconds), bed_sharing.threads_each, bed.particles, bed.steps,
        bed.particle_steps_per_second, bed.probe_seconds);
  }
  if (point) {
    std::cout << fmt::format(
        "  {} simulation(s) of the design to run, about {} each (the median of the points "
        "already in {})\n",
        runs, duration_text(*point), options.directory.string());
  } else {
    std::cout << fmt::format(
        "  {} simulation(s) of the design to run: not measured (no point in {} yet); the progress "
        "line's ETA gives them once the first has run\n",
        runs, options.directory.string());
  }
}

/// What happens after the design points: the fit, refinement, optimum and verification.
void describe_analysis(const AnalysisSettings& settings) {
  if (!settings.enabled) return;
  std::cout << fmt::format("\nthen: surrogates ({}) of {}", settings.model,
                           settings.responses.empty()
                               ? std::string("every response that varies")
                               : fmt::format("{}", fmt::join(settings.responses, ", ")));
  if (settings.objective) {
    std::cout << fmt::format("; {} of {} over {}",
                             settings.sense == optimizer::Sense::minimise ? "minimum" : "maximum",
                             *settings.objective, fmt::join(settings.variables, ", "));
    if (!settings.constraints.empty()) {
      std::cout << fmt::format(" with {} constraint(s)", settings.constraints.size());
    }
    if (settings.rounds > 0) {
      std::cout << fmt::format("; up to {} refinement round(s) of {} point(s)", settings.rounds,
                               settings.batch);
    }
    if (settings.verify) std::cout << "; one verification run at the optimum";
  }
  std::cout << '\n';
}

void describe_plan(const config::Config& config, const RunOptions& options) {
  const Plan plan = plan_for(config, options.directory);
  const ReplicateSettings replicates = read_replicates(config);
  std::set<std::string> beds;
  std::cout << fmt::format("campaign '{}': {} design, {} points", plan.name, plan.method,
                           plan.values.rows());
  if (replicates.count > 1) {
    std::cout << fmt::format(" x {} replicates ({} scan placement)", replicates.count,
                             replicates.random_placement ? "random" : "fixed");
  }
  std::cout << "\n\n  id";
  for (const Factor& f : plan.factors) std::cout << fmt::format("  {:>14}", f.key);
  std::cout << fmt::format("  {:>14}\n", replicates.count > 1 ? "bed (replicate 1)" : "bed");
  for (Eigen::Index i = 0; i < plan.values.rows(); ++i) {
    std::string first;
    for (int r = 1; r <= replicates.count; ++r) {
      config::Config point = point_config(config, plan, i);
      apply_replicate(point, replicates, r);
      const std::string fingerprint = bed_fingerprint(point);
      if (!fs::exists(bed_directory_in(options.directory, fingerprint) / kBedMarker)) {
        beds.insert(fingerprint);  // a bed the store holds is not made again
      }
      if (r == 1) first = fingerprint;
    }
    std::cout << fmt::format("  {:>2}", i + 1);
    for (Eigen::Index j = 0; j < plan.values.cols(); ++j) {
      std::cout << fmt::format("  {:>14.6g}", plan.values(i, j));
    }
    std::cout << fmt::format("  {:>14}\n", first.substr(0, 8));
  }
  if (plan.space_filling) {
    const design::SpaceFillingReport& r = *plan.space_filling;
    std::cout << fmt::format(
        "\nspace filling: minimum distance {:.4f} (random LHS {:.4f}), centred L2 discrepancy "
        "{:.5f} (random LHS {:.5f})\n",
        r.min_distance, r.random_min_distance, r.discrepancy, r.random_discrepancy);
  }
  describe_analysis(read_analysis_settings(config, factor_keys(plan)));
  for (const config::Diagnostic& w : design_warnings(config, plan)) {
    std::cout << '\n' << w.format("warning") << '\n';
  }
  describe_cost(config, plan, options, beds.size(),
                static_cast<std::size_t>(plan.values.rows() * replicates.count));
}

}  // namespace

CampaignOutcome run_campaign(const config::Config& config, const RunOptions& options,
                             PointExecutor& executor) {
  if (options.dry_run) {
    describe_plan(config, options);
    return {};
  }
  Run run(config, options, executor);
  return run.go();
}

}  // namespace dmls::campaign
