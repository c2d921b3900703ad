#include "simulation_output.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "engine/io/particle_csv.hpp"
#include "store/hdf5_writer.hpp"

namespace dmls::simulation {

namespace {

struct Column {
  const char* name;
  const char* unit;
  double (*value)(const TimeSeriesRow&);
};

// The numeric columns, in file order (stage is a text column after time).
const std::vector<Column>& numeric_columns() {
  static const std::vector<Column> columns = {
      {"time", "s", [](const TimeSeriesRow& r) { return r.time; }},
      {"layer", "1", [](const TimeSeriesRow& r) { return double(r.layer); }},
      {"particles", "1", [](const TimeSeriesRow& r) { return double(r.particles); }},
      {"mean_temperature", "K", [](const TimeSeriesRow& r) { return r.bed.mean; }},
      {"min_temperature", "K", [](const TimeSeriesRow& r) { return r.bed.min; }},
      {"max_temperature", "K", [](const TimeSeriesRow& r) { return r.bed.max; }},
      {"std_temperature", "K", [](const TimeSeriesRow& r) { return r.bed.standard_deviation; }},
      {"scanned_mean_temperature", "K", [](const TimeSeriesRow& r) { return r.scanned.mean; }},
      {"scanned_std_temperature", "K",
       [](const TimeSeriesRow& r) { return r.scanned.standard_deviation; }},
      {"absorbed_energy", "J", [](const TimeSeriesRow& r) { return r.ledger.absorbed; }},
      {"imposed_energy", "J", [](const TimeSeriesRow& r) { return r.ledger.imposed; }},
      {"stored_energy", "J", [](const TimeSeriesRow& r) { return r.ledger.stored; }},
      {"lost_to_walls", "J", [](const TimeSeriesRow& r) { return r.ledger.lost_to_walls; }},
      {"radiated_energy", "J", [](const TimeSeriesRow& r) { return r.ledger.radiated; }},
      {"beam_missed_energy", "J", [](const TimeSeriesRow& r) { return r.beam_missed; }},
      {"beam_x", "m", [](const TimeSeriesRow& r) { return r.beam_x; }},
      {"beam_y", "m", [](const TimeSeriesRow& r) { return r.beam_y; }},
      {"beam_on", "1", [](const TimeSeriesRow& r) { return r.beam_on ? 1.0 : 0.0; }},
  };
  return columns;
}

std::ofstream open_csv(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write the file", file.string()));
  return out;
}

}  // namespace

const std::vector<std::string>& time_series_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> list;
    for (const Column& c : numeric_columns()) {
      list.push_back(c.name);
      if (list.size() == 1) list.push_back("stage");
    }
    return list;
  }();
  return names;
}

namespace {

/// `file` with whatever an earlier run left there removed: a run's outputs replace, never extend,
/// an earlier run's (the snapshot writer appends to an existing file, and a truncated one from a
/// killed run cannot even be opened).
std::filesystem::path without_old(std::filesystem::path file) {
  std::filesystem::remove(file);
  return file;
}

}  // namespace

SimulationOutput::SimulationOutput(std::filesystem::path directory, engine::ScanRectangle area)
    : directory_(std::move(directory)),
      scan_area_(area),
      csv_(open_csv(directory_ / "timeseries.csv")),
      snapshots_(without_old(directory_ / "snapshots.h5")) {
  for (std::size_t k = 0; k < time_series_columns().size(); ++k) {
    csv_ << (k ? "," : "") << time_series_columns()[k];
  }
  csv_ << '\n';
}

void SimulationOutput::sample(const engine::ProcessState& s) {
  if (s.particles.empty()) return;  // before the first pour: no bed to describe
  TimeSeriesRow row{s.time,
                    std::string(s.stage_type),
                    s.position.layer,
                    s.particles.size(),
                    temperature_statistics(s.particles),
                    temperature_statistics(s.particles, scan_area_),
                    s.ledger,
                    s.beam_missed,
                    s.beam_x,
                    s.beam_y,
                    s.beam_on};
  const auto& columns = numeric_columns();
  for (std::size_t k = 0; k < columns.size(); ++k) {
    csv_ << (k ? "," : "") << fmt::format("{}", columns[k].value(row));
    if (k == 0) csv_ << ',' << row.stage;
  }
  csv_ << '\n';
  rows_.push_back(std::move(row));
}

void SimulationOutput::snapshot(const engine::ProcessState& s) {
  snapshots_.write(s.particles, s.time, static_cast<std::int64_t>(rows_.size()), s.stage_type);
}

void SimulationOutput::scan_path(int layer, const engine::ScanPath& path) {
  path.write_csv((directory_ / fmt::format("scan_path_layer{}.csv", layer)).string());
}

void SimulationOutput::stage_finished(const engine::ProcessState& s,
                                      const engine::StageReport& report) {
  csv_.flush();
  if (report.type == "recoat" && report.layer == 1) {
    engine::write_particle_csv(directory_ / "bed.csv", s.particles);
  }
}

void SimulationOutput::note(std::string_view text) {
  notes_.emplace_back(text);
}

void SimulationOutput::finish() {
  csv_.flush();
  write_time_series_hdf5(directory_ / "timeseries.h5", rows_);
}

void write_time_series_hdf5(const std::filesystem::path& file,
                            const std::vector<TimeSeriesRow>& rows) {
  store::Hdf5Writer h5(file, store::Hdf5Writer::Mode::create);
  h5.group("/timeseries");
  for (const Column& c : numeric_columns()) {
    std::vector<double> values;
    values.reserve(rows.size());
    for (const TimeSeriesRow& r : rows) values.push_back(c.value(r));
    h5.write(fmt::format("/timeseries/{}", c.name), values, c.unit);
  }
  std::vector<std::string> stages;
  for (const TimeSeriesRow& r : rows) stages.push_back(r.stage);
  h5.write("/timeseries/stage", stages);
}

}  // namespace dmls::simulation
