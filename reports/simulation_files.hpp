#pragma once
// What the reports read from a simulation's output directory (docs/output.md): summary.json, the
// scan paths, and which snapshot shows the end of the laser stage.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "reports/snapshot_reader.hpp"

namespace dmls::reports {

/// The bed's box (summary.json "bed"), m.
struct BedGeometry {
  double length = 0.0;
  double width = 0.0;
  double wall_height = 0.0;
  double layer_thickness = 0.0;
};

/// One process stage of summary.json "stages".
struct StageSpan {
  std::string type;
  int layer = 1;
  double start_time = 0.0;  ///< s
  double end_time = 0.0;    ///< s
};

/// The laser's scan rectangle, m (summary.json "scan_area"; absent without a laser stage and in
/// summaries written before it).
struct ScanArea {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
};

struct SimulationSummary {
  nlohmann::json json;  ///< the whole file
  std::optional<BedGeometry> bed;
  std::optional<ScanArea> scan_area;
  std::vector<StageSpan> stages;
  std::vector<std::string> warnings;
};

/// Reads `directory`/summary.json; throws std::runtime_error naming the file.
SimulationSummary read_summary(const std::filesystem::path& directory);

struct ScanPathFile {
  int layer = 1;
  std::filesystem::path file;
};
/// The scan_path_layer<k>.csv files of `directory`, by layer.
std::vector<ScanPathFile> scan_path_files(const std::filesystem::path& directory);

/// The last snapshot taken in a laser stage, else the last one; nullopt without snapshots.
std::optional<FrameHeader> end_of_laser_frame(const std::vector<FrameHeader>& frames);

}  // namespace dmls::reports
