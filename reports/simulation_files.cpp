#include "simulation_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <stdexcept>

#include "csv/text_file.hpp"

namespace dmls::reports {

namespace fs = std::filesystem;

SimulationSummary read_summary(const fs::path& directory) {
  const fs::path file = directory / "summary.json";
  SimulationSummary summary;
  try {
    summary.json = nlohmann::json::parse(csv::read_text(file));
    if (const auto bed = summary.json.find("bed"); bed != summary.json.end()) {
      summary.bed = BedGeometry{bed->at("length"), bed->at("width"), bed->at("wall_height"),
                                bed->at("layer_thickness")};
    }
    if (const auto area = summary.json.find("scan_area"); area != summary.json.end()) {
      summary.scan_area =
          ScanArea{area->at("x_min"), area->at("x_max"), area->at("y_min"), area->at("y_max")};
    }
    for (const auto& s : summary.json.at("stages")) {
      summary.stages.push_back({s.at("type"), s.at("layer"), s.at("start_time"), s.at("end_time")});
    }
    summary.warnings = summary.json.value("warnings", std::vector<std::string>{});
  } catch (const nlohmann::json::exception& malformed) {
    throw std::runtime_error(
        fmt::format("{}: not a simulation summary: {}", file.string(), malformed.what()));
  }
  return summary;
}

std::vector<ScanPathFile> scan_path_files(const fs::path& directory) {
  static const std::regex pattern(R"(scan_path_layer(\d+)\.csv)");
  std::vector<ScanPathFile> files;
  for (const auto& entry : fs::directory_iterator(directory)) {
    std::smatch match;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, match, pattern)) {
      files.push_back({std::stoi(match[1].str()), entry.path()});
    }
  }
  std::sort(files.begin(), files.end(),
            [](const ScanPathFile& a, const ScanPathFile& b) { return a.layer < b.layer; });
  return files;
}

std::optional<FrameHeader> end_of_laser_frame(const std::vector<FrameHeader>& frames) {
  if (frames.empty()) return std::nullopt;
  const auto laser = std::find_if(frames.rbegin(), frames.rend(),
                                  [](const FrameHeader& f) { return f.stage == "laser"; });
  return laser != frames.rend() ? *laser : frames.back();
}

}  // namespace dmls::reports
