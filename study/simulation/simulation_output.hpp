#pragma once
// What `dmls-study simulate` writes: the process observer that turns a run into files.
//
// In the output directory:
//   timeseries.csv   one row per sample: time, stage, layer, bed and scanned-region temperature
//                    statistics, the energy ledger (J, cumulative), the beam position
//   timeseries.h5    the same columns as datasets of /timeseries (written when the run ends)
//   snapshots.h5     particle snapshots at stage ends and at output.snapshot_interval
//   scan_path_layer<k>.csv   the laser path of layer k
//   bed.csv          the powder bed after layer 1's recoat, re-usable as powder.file
//   summary.json     the headline numbers (see write_summary)
// The CSV is flushed at every stage end, so an interrupted run leaves its finished stages.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/io/snapshot_hdf5.hpp"
#include "engine/process/process_run.hpp"
#include "simulation/bed_statistics.hpp"

namespace dmls::simulation {

/// One row of the time series.
struct TimeSeriesRow {
  double time = 0.0;
  std::string stage;
  int layer = 1;
  std::size_t particles = 0;
  TemperatureStatistics bed;
  TemperatureStatistics scanned;
  engine::HeatLedger ledger;
  double beam_missed = 0.0;
  double beam_x = 0.0, beam_y = 0.0;
  bool beam_on = false;
};

class SimulationOutput : public engine::ProcessObserver {
 public:
  /// `scan_area` defines the scanned region of the statistics.
  SimulationOutput(std::filesystem::path directory, engine::ScanRectangle scan_area);

  void sample(const engine::ProcessState& state) override;
  void snapshot(const engine::ProcessState& state) override;
  void scan_path(int layer, const engine::ScanPath& path) override;
  void stage_finished(const engine::ProcessState& state,
                      const engine::StageReport& report) override;
  void note(std::string_view text) override;

  /// Writes timeseries.h5; call once the run has ended.
  void finish();
  const std::vector<TimeSeriesRow>& rows() const { return rows_; }
  const std::vector<std::string>& notes() const { return notes_; }
  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path directory_;
  engine::ScanRectangle scan_area_;
  std::ofstream csv_;
  engine::SnapshotWriter snapshots_;
  std::vector<TimeSeriesRow> rows_;
  std::vector<std::string> notes_;
};

/// The columns of timeseries.csv, in order.
const std::vector<std::string>& time_series_columns();
/// Writes rows as timeseries.h5-style datasets into group `group` of an open HDF5 file path.
void write_time_series_hdf5(const std::filesystem::path& file,
                            const std::vector<TimeSeriesRow>& rows);

}  // namespace dmls::simulation
