// libFuzzer target of the input loader (docs/guarantees.md, "Fuzzing"): arbitrary bytes go through
// what `dmls-study check` and `dmls-study campaign --dry-run` do with a file before anything is
// run or written:
//
//   - a validation file ([validation] alone) is read as one;
//   - any other text is loaded as an input file (nesting limit, "sets nothing", schema, units,
//     ranges, the consistency rules) and its resolved table formatted;
//   - a campaign's plan is made (design, points), its design warnings, analysis settings, design
//     size and replicates checked, and a few of its points set up as a run would (the factors
//     set, the replicate's seed and shift, the fingerprints, the derived columns);
//   - the process setup of the input (and of those points) is built, as `simulate`, the dry run's
//     estimate and each point do.
//
// config::InputError is the program's refusal of an input, so it is a normal outcome here. Any
// other exception, a crash, a sanitizer report or a hang is a finding: the target lets the
// exception escape, and the terminate handler names its type and message before libFuzzer's
// abort handler prints the stack of the throw.
//
// The bytes are taken as the text of /nonexistent/fuzz/input.toml, so that the relative paths an
// input names (design.points, powder.file) are missing files; nothing here writes a file.

#include <cxxabi.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

#include "campaign/analyse/analysis_settings.hpp"
#include "campaign/analyse/response_models.hpp"
#include "campaign/plan/campaign_plan.hpp"
#include "campaign/plan/design_checks.hpp"
#include "campaign/plan/replicates.hpp"
#include "campaign/plan/study_schema.hpp"
#include "config/diagnostic.hpp"
#include "config/listing.hpp"
#include "config/loader.hpp"
#include "simulation/process_config.hpp"
#include "validation/validation_file.hpp"

namespace {

using dmls::config::Config;

const std::filesystem::path kFile = "/nonexistent/fuzz/input.toml";

/// The points of a plan a run is set up for here: at most 9, spread over the rows (the first and
/// last included, which hold a factorial design's corners).
std::vector<Eigen::Index> sampled_rows(Eigen::Index rows) {
  std::vector<Eigen::Index> chosen;
  constexpr Eigen::Index kSampled = 9;
  if (rows <= kSampled) {
    for (Eigen::Index i = 0; i < rows; ++i) chosen.push_back(i);
    return chosen;
  }
  for (Eigen::Index k = 0; k < kSampled; ++k) chosen.push_back(k * (rows - 1) / (kSampled - 1));
  return chosen;
}

/// A maximin Latin hypercube of many points is a search of seconds to minutes by design
/// (docs/designs.md: 2 s for 300 points), not a hang; such a campaign is checked up to its plan.
bool long_design_search(const Config& config) {
  constexpr std::int64_t kSearchedHere = 64;
  return config.text("design.method") == "lhs" &&
         config.text("design.space_filling") == "maximin" &&
         config.integer("design.samples") > kSearchedHere;
}

void check_campaign(const Config& config) {
  namespace campaign = dmls::campaign;
  if (long_design_search(config)) return;
  const campaign::Plan plan = campaign::make_plan(config);
  (void)campaign::design_warnings(config, plan);
  std::vector<std::string> keys;
  for (const campaign::Factor& f : plan.factors) keys.push_back(f.key);
  const campaign::AnalysisSettings analysis = campaign::read_analysis_settings(config, keys);
  if (analysis.enabled) campaign::check_design_size(config, analysis, plan);
  const campaign::ReplicateSettings replicates = campaign::read_replicates(config);
  (void)campaign::inputs_fingerprint(config);
  for (const Eigen::Index row : sampled_rows(plan.values.rows())) {
    for (int r = 1; r <= std::min(replicates.count, 2); ++r) {
      Config point = campaign::point_config(config, plan, row);
      campaign::apply_replicate(point, replicates, r);
      (void)campaign::bed_fingerprint(point);
      (void)campaign::derived_columns(point);
      (void)dmls::simulation::process_setup(point);
    }
  }
}

void check_input(const std::string& text) {
  if (dmls::validation::is_validation_text(text, kFile)) {
    (void)dmls::validation::read_validation_text(text, kFile);
    return;
  }
  const Config config = dmls::config::load_input_text(text, kFile, dmls::campaign::study_schema());
  (void)dmls::config::format_resolved(config);
  if (config.is_campaign()) check_campaign(config);
  (void)dmls::simulation::process_setup(config);
}

/// Names the exception that escaped (type and message) before the abort.
[[noreturn]] void report_escaped_exception() {
  if (const std::exception_ptr escaped = std::current_exception()) {
    try {
      std::rethrow_exception(escaped);
    } catch (const std::exception& e) {
      int status = 0;
      const std::unique_ptr<char, decltype(&std::free)> type(
          abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status), &std::free);
      std::fprintf(stderr, "==fuzz_input== an exception other than InputError escaped: %s: %s\n",
                   status == 0 ? type.get() : typeid(e).name(), e.what());
    } catch (...) {
      std::fprintf(stderr, "==fuzz_input== an exception of a non-standard type escaped\n");
    }
  }
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::set_terminate(report_escaped_exception);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_input(text);
  } catch (const dmls::config::InputError&) {
    // The input is refused, with its locations: the expected outcome of most inputs.
  }
  return 0;
}
