#include "store_merge.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "campaign/plan/study_schema.hpp"
#include "campaign/store/campaign_store.hpp"
#include "config/loader.hpp"

namespace dmls::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_manifest(const fs::path& store) {
  const fs::path file = store / "manifest.json";
  if (!fs::exists(file)) {
    throw ForeignStore(fmt::format("{}: not a campaign store (no manifest.json)", store.string()));
  }
  std::ifstream in(file);
  return json::parse(in);
}

/// Every point of a manifest, the design's then the added ones, by id - 1.
std::vector<json> manifest_points(const json& manifest) {
  std::vector<json> points(manifest.at("points").begin(), manifest.at("points").end());
  for (const json& added : manifest.value("added", json::array()))
    points.push_back(added.at("point"));
  return points;
}

/// The plan a manifest records, without recomputing the design.
Plan plan_from_manifest(const json& manifest) {
  Plan plan;
  plan.name = manifest.at("campaign");
  plan.method = manifest.at("method");
  for (const json& f : manifest.at("factors")) {
    plan.factors.push_back(
        {f.at("key"), f.at("min"), f.at("max"), f.at("log"), f.at("integer"), f.at("unit")});
  }
  const std::vector<json> points = manifest_points(manifest);
  plan.values.resize(static_cast<Eigen::Index>(points.size()),
                     static_cast<Eigen::Index>(plan.factors.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = 0; j < plan.factors.size(); ++j) {
      plan.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = points[i].at(j);
    }
  }
  plan.origins.assign(manifest.at("points").size(), PointOrigin{});
  for (const json& added : manifest.value("added", json::array())) {
    plan.origins.push_back({point_kind_from_name(added.at("kind")), added.at("round")});
  }
  return plan;
}

/// Why `partial` is not a part of the campaign `reference` describes; empty when it is.
std::string foreign_because(const json& partial, const json& reference) {
  if (partial.at("campaign") != reference.at("campaign")) {
    return fmt::format("it holds the campaign '{}', not '{}'",
                       partial.at("campaign").get<std::string>(),
                       reference.at("campaign").get<std::string>());
  }
  if (partial.at("inputs") != reference.at("inputs")) {
    return "its simulation inputs differ (another inputs fingerprint)";
  }
  if (partial.at("factors") != reference.at("factors") ||
      partial.at("method") != reference.at("method")) {
    return "its design's factors or method differ";
  }
  return {};
}

/// Copies a directory into place through a temporary name, replacing what was there.
void copy_into_place(const fs::path& from, const fs::path& to) {
  const fs::path temporary = to.string() + ".merging";
  fs::remove_all(temporary);
  fs::copy(from, temporary, fs::copy_options::recursive);
  fs::remove_all(to);
  fs::rename(temporary, to);
}

/// The ids of the finished points of a store, with their directories.
std::vector<std::pair<int, fs::path>> finished_points(const fs::path& store) {
  std::vector<std::pair<int, fs::path>> found;
  if (!fs::exists(store / "points")) return found;
  for (const auto& entry : fs::directory_iterator(store / "points")) {
    if (!fs::exists(entry.path() / "result.json")) continue;
    std::ifstream in(entry.path() / "result.json");
    found.emplace_back(json::parse(in).at("id").get<int>(), entry.path());
  }
  return found;
}

/// Checks every finished point of `partial` against the campaign's points before any is copied.
void check_points(const fs::path& partial, const json& manifest, const json& reference) {
  const std::vector<json> theirs = manifest_points(manifest);
  const std::vector<json> ours = manifest_points(reference);
  for (const auto& [id, directory] : finished_points(partial)) {
    const auto row = static_cast<std::size_t>(id - 1);
    if (row >= ours.size() || row >= theirs.size() || theirs[row] != ours[row]) {
      throw ForeignStore(
          fmt::format("{}: cannot merge it: its point {} is not point {} of the campaign's design",
                      partial.string(), id, id));
    }
  }
}

void merge_one(const fs::path& campaign, const fs::path& partial, MergeOutcome& outcome) {
  for (const auto& [id, directory] : finished_points(partial)) {
    const fs::path target = campaign / "points" / directory.filename();
    if (fs::exists(target / "result.json")) {
      ++outcome.present;
      continue;
    }
    copy_into_place(directory, target);
    ++outcome.copied;
  }
  if (!fs::exists(partial / "beds")) return;
  for (const auto& entry : fs::directory_iterator(partial / "beds")) {
    const fs::path target = campaign / "beds" / entry.path().filename();
    if (!fs::exists(entry.path() / kBedMarker) || fs::exists(target / kBedMarker)) continue;
    copy_into_place(entry.path(), target);
    ++outcome.beds;
  }
}

}  // namespace

std::vector<fs::path> partial_stores(const fs::path& campaign) {
  std::vector<fs::path> found;
  if (!fs::exists(campaign / "partials")) return found;
  for (const auto& entry : fs::directory_iterator(campaign / "partials")) {
    if (fs::exists(entry.path() / "manifest.json")) found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

MergeOutcome merge_partials(const fs::path& campaign, const std::vector<fs::path>& partials) {
  if (partials.empty()) {
    throw ForeignStore(fmt::format("{}: no partial stores to merge (none under {})",
                                   campaign.string(), (campaign / "partials").string()));
  }
  const bool stored = fs::exists(campaign / "manifest.json");
  const json reference = read_manifest(stored ? campaign : partials.front());
  for (const fs::path& partial : partials) {
    const json manifest = read_manifest(partial);
    const std::string why = foreign_because(manifest, reference);
    if (!why.empty()) {
      throw ForeignStore(
          fmt::format("{}: cannot merge it into {}: {}", partial.string(), campaign.string(), why));
    }
    check_points(partial, manifest, reference);
  }
  fs::create_directories(campaign / "points");
  fs::create_directories(campaign / "beds");
  std::ofstream(campaign / "campaign.log", std::ios::app).flush();
  if (!stored) {
    for (const char* name : {"manifest.json", "campaign.toml"}) {
      fs::copy_file(partials.front() / name, campaign / name, fs::copy_options::overwrite_existing);
    }
  }
  MergeOutcome outcome;
  outcome.partials = static_cast<int>(partials.size());
  for (const fs::path& partial : partials) merge_one(campaign, partial, outcome);
  const config::Config config = config::load_input(campaign / "campaign.toml", study_schema());
  const Plan plan = plan_from_manifest(reference);
  const CampaignStore store(campaign, plan, config, false);
  store.write_tables(plan, config, store.records());
  return outcome;
}

}  // namespace dmls::campaign
