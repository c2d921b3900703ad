#include "compare_report.hpp"

#include <fmt/format.h>

#include <optional>
#include <string>

#include "csv/text_file.hpp"
#include "reports/campaign_comparison.hpp"
#include "reports/campaign_files.hpp"
#include "reports/input_differences.hpp"
#include "reports/report_error.hpp"
#include "reports/simulation_comparison.hpp"
#include "reports/simulation_files.hpp"

namespace dmls::reports {

namespace fs = std::filesystem;

namespace {

/// The copy of its input file `dmls-study simulate` keeps in its output directory.
constexpr const char* kSimulationInput = "input.toml";

/// An input file's text and the name to give it in messages.
struct InputText {
  std::string text;
  std::string source;
};

std::optional<InputText> simulation_input(const fs::path& directory) {
  const fs::path file = directory / kSimulationInput;
  if (!fs::exists(file)) return std::nullopt;
  return InputText{csv::read_text(file), file.string()};
}

ComparisonSection inputs_section(const std::optional<InputText>& first,
                                 const std::optional<InputText>& second,
                                 const fs::path& first_directory,
                                 const fs::path& second_directory) {
  ComparisonSection section{"Inputs that differ", {}};
  if (!first || !second) {
    const fs::path& missing = first ? second_directory : first_directory;
    section.blocks.push_back(ComparisonNotice{fmt::format(
        "{} keeps no copy of its input ({}; simulations run before dmls-study kept one, and a "
        "campaign's point directories, have none): the inputs are not compared",
        missing.string(), kSimulationInput)});
    return section;
  }
  const std::vector<KeyDifference> differences = input_differences(
      input_keys(first->text, first->source), input_keys(second->text, second->source));
  if (differences.empty()) {
    section.blocks.push_back(ComparisonParagraph{fmt::format(
        "{} and {} set the same keys to the same values.", first->source, second->source)});
    return section;
  }
  section.blocks.push_back(ComparisonParagraph{fmt::format(
      "{} and {} differ in {} key{}, compared as written (\"100 W\" and \"0.1 kW\" differ "
      "here); a key not set takes its default or the material preset's value.",
      first->source, second->source, differences.size(), differences.size() == 1 ? "" : "s")});
  ComparisonTable table{"", {"key", "A", "B"}, {}, {3, ColumnAlignment::left}};
  for (const KeyDifference& d : differences) {
    table.rows.push_back({d.name, d.first.value_or("(not set)"), d.second.value_or("(not set)")});
  }
  section.blocks.push_back(table);
  return section;
}

std::string campaign_legend(const fs::path& directory, const CampaignFiles& files) {
  std::string text = fmt::format("{}: campaign {}", directory.string(),
                                 files.manifest.value("campaign", std::string("(unnamed)")));
  if (!files.intent.description.empty()) text += " — " + files.intent.description;
  return text;
}

std::string simulation_legend(const fs::path& directory, const SimulationSummary& summary) {
  return fmt::format("{}: simulation of {}", directory.string(),
                     summary.json.value("input", std::string("(input not named)")));
}

Comparison compare_campaigns(const fs::path& first, const fs::path& second) {
  const CampaignFiles a = read_campaign_files(first);
  const CampaignFiles b = read_campaign_files(second);
  Comparison comparison;
  comparison.legend = {{"A", campaign_legend(first, a)}, {"B", campaign_legend(second, b)}};
  comparison.sections.push_back(inputs_section(
      InputText{a.campaign_file, (first / "campaign.toml").string()},
      InputText{b.campaign_file, (second / "campaign.toml").string()}, first, second));
  for (ComparisonSection& s : campaign_sections(a, b)) comparison.sections.push_back(std::move(s));
  return comparison;
}

SimulationSummary summary_of(const fs::path& directory) {
  try {
    return read_summary(directory);
  } catch (const std::runtime_error& malformed) {
    throw ReportError(malformed.what());
  }
}

Comparison compare_simulations(const fs::path& first, const fs::path& second) {
  const SimulationSummary a = summary_of(first);
  const SimulationSummary b = summary_of(second);
  Comparison comparison;
  comparison.legend = {{"A", simulation_legend(first, a)}, {"B", simulation_legend(second, b)}};
  comparison.sections.push_back(
      inputs_section(simulation_input(first), simulation_input(second), first, second));
  for (ComparisonSection& s : simulation_sections(a, b)) {
    comparison.sections.push_back(std::move(s));
  }
  return comparison;
}

}  // namespace

OutputKind output_kind(const fs::path& directory) {
  if (!fs::is_directory(directory)) {
    throw ReportError(fmt::format("{}: no such directory", directory.string()));
  }
  if (fs::exists(directory / "manifest.json")) return OutputKind::campaign;
  if (fs::exists(directory / "summary.json")) return OutputKind::simulation;
  throw ReportError(fmt::format(
      "{}: neither a campaign store (manifest.json) nor a simulation's output (summary.json)",
      directory.string()));
}

Comparison compare_outputs(const fs::path& first, const fs::path& second) {
  const OutputKind a = output_kind(first);
  const OutputKind b = output_kind(second);
  if (a != b) {
    const fs::path& campaign = a == OutputKind::campaign ? first : second;
    const fs::path& simulation = a == OutputKind::campaign ? second : first;
    throw ReportError(fmt::format(
        "{} is a campaign store and {} a simulation's output: compare two campaigns, or two "
        "simulations (a point of the campaign, {}, is a simulation's output)",
        campaign.string(), simulation.string(), (campaign / "points" / "000001").string()));
  }
  Comparison comparison = a == OutputKind::campaign ? compare_campaigns(first, second)
                                                    : compare_simulations(first, second);
  comparison.title =
      fmt::format("Comparison of {} (A) and {} (B)", first.string(), second.string());
  return comparison;
}

}  // namespace dmls::reports
