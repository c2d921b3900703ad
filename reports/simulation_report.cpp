#include "simulation_report.hpp"

#include <fmt/format.h>

#include "csv/text_file.hpp"
#include "reports/html_page.hpp"
#include "reports/plot_section.hpp"
#include "reports/simulation_files.hpp"
#include "reports/simulation_plots.hpp"

namespace dmls::reports {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string number(const json& value, const char* unit = "") {
  if (!value.is_number()) return "–";
  return fmt::format("{:.5g}{}{}", value.get<double>(), *unit ? " " : "", unit);
}

std::string laser_end_row_name(const std::string& key) {
  return key == "scanned_region" ? "scanned region" : "scanned surface";
}

void add_headline(HtmlPage& page, const SimulationSummary& s, const ReportOptions& options) {
  const json& j = s.json;
  page.heading("Run");
  page.definitions({
      {"input file", j.value("input", std::string("–"))},
      {"software", options.software_version},
      {"particles", number(j["particles"]["count"])},
      {"sintered / molten / boiled",
       fmt::format("{} / {} / {}", number(j["particles"]["sintered"]),
                   number(j["particles"]["molten"]), number(j["particles"]["boiled"]))},
      {"peak mean bed temperature", number(j["peak_mean_temperature"], "K")},
      {"final mean bed temperature", number(j["final_mean_temperature"], "K")},
      {"peak particle temperature", number(j["peak_particle_temperature"], "K")},
      {"computing time", number(j["wall_seconds"], "s")},
  });
}

void add_laser_end(HtmlPage& page, const json& summary) {
  page.heading("At the end of the laser stage");
  const auto found = summary.find("after_laser");
  if (found == summary.end()) {
    page.notice("The run has no laser stage.");
    return;
  }
  std::vector<std::vector<std::string>> rows;
  for (const char* key : {"scanned_region", "scanned_surface"}) {
    const json& r = (*found)[key];
    rows.push_back({laser_end_row_name(key), number(r["count"]), number(r["mean"]),
                    number(r["min"]), number(r["max"]), number(r["std"])});
  }
  page.paragraph(fmt::format("At t = {}; hatch modulation of the surface: {}.",
                             number((*found)["time"], "s"),
                             number((*found)["hatch_modulation"], "K")));
  page.table({"region", "particles", "mean (K)", "min (K)", "max (K)", "std (K)"}, rows);
}

void add_energy(HtmlPage& page, const json& energy) {
  page.heading("Energy ledger");
  std::vector<std::vector<std::string>> rows;
  for (const char* key :
       {"absorbed", "imposed", "stored", "lost_to_walls", "radiated", "beam_missed", "imbalance"}) {
    rows.push_back({key, number(energy[key], "J")});
  }
  rows.push_back({"relative imbalance", number(energy["relative_imbalance"])});
  page.table({"quantity", "value"}, rows);
}

void add_stages(HtmlPage& page, const json& stages) {
  page.heading("Stages");
  std::vector<std::vector<std::string>> rows;
  for (const json& s : stages) {
    rows.push_back({s.value("type", ""), number(s["layer"]), number(s["start_time"], "s"),
                    number(s["end_time"], "s"), number(s["steps"]), number(s["time_step"], "s"),
                    number(s["particles"]), number(s["wall_seconds"], "s"), s.value("note", "")});
  }
  page.table({"stage", "layer", "start", "end", "steps", "time step", "particles", "computing time",
              "note"},
             rows);
}

void add_notes(HtmlPage& page, const std::string& heading, const std::vector<std::string>& notes,
               const std::string& none) {
  page.heading(heading);
  if (notes.empty()) {
    page.paragraph(none);
  } else {
    page.bullet_list(notes);
  }
}

}  // namespace

std::vector<PlotOutcome> draw_simulation_plots(const fs::path& simulation, const PlotFolder& folder,
                                               std::vector<std::string>& notes) {
  std::vector<PlotOutcome> plots;
  const SimulationSummary summary = read_summary(simulation);
  if (fs::exists(simulation / "timeseries.csv")) {
    plots.push_back(folder.draw(temperature_history_plot(
        csv::CsvFile::read(simulation / "timeseries.csv"), summary.stages)));
  } else {
    notes.push_back(
        fmt::format("{}: no timeseries.csv, so no temperature history", simulation.string()));
  }
  if (!fs::exists(simulation / "snapshots.h5")) {
    notes.push_back(
        fmt::format("{}: no snapshots.h5, so no views of the bed", simulation.string()));
    return plots;
  }
  const auto header = end_of_laser_frame(list_frames(simulation / "snapshots.h5"));
  if (!header) {
    notes.push_back(fmt::format("{}: snapshots.h5 holds no snapshot", simulation.string()));
    return plots;
  }
  const ParticleFrame frame = read_frame(simulation / "snapshots.h5", header->name);
  const std::vector<ScanPathFile> paths = scan_path_files(simulation);
  std::optional<csv::CsvFile> path;
  if (!paths.empty()) path = csv::CsvFile::read(paths.back().file);
  plots.push_back(
      folder.draw(bed_top_view_plot(frame, BedField::temperature, path, summary.scan_area)));
  plots.push_back(
      folder.draw(bed_top_view_plot(frame, BedField::heat_flow, path, summary.scan_area)));
  plots.push_back(folder.draw(bed_section_plot(frame)));
  return plots;
}

void add_paraview_section(HtmlPage& page, const ParaviewExport& exported,
                          const std::string& folder_label) {
  page.heading("ParaView files");
  page.paragraph(fmt::format(
      "In {}: open particles.pvd for the particles over time (fields radius, temperature, "
      "heat_flow, velocity, id, stage, thermal_state; apply Glyph → Sphere, scale by radius, "
      "scale factor 2), walls.vtp and scan_path_layer<k>.vtp for the geometry.",
      folder_label));
  std::vector<std::string> files;
  for (const fs::path& f : exported.files) files.push_back(f.string());
  page.bullet_list(files);
  for (const std::string& note : exported.notes) page.notice(note);
}

ReportOutcome write_simulation_report(const fs::path& directory, const ReportOptions& options) {
  const SimulationSummary summary = read_summary(directory);
  ReportOutcome outcome;
  const PlotFolder folder(directory / "plots", options.gnuplot);
  const std::vector<PlotOutcome> plots = draw_simulation_plots(directory, folder, outcome.notes);
  const ParaviewExport exported = export_paraview(directory, directory / "paraview");
  outcome.skipped_plots = skipped_plots(plots);

  HtmlPage page(fmt::format("Simulation report: {}", summary.json.value("input", "")));
  add_headline(page, summary, options);
  add_notes(page, "Warnings", summary.warnings, "The run gave no warnings.");
  add_laser_end(page, summary.json);
  add_energy(page, summary.json["energy"]);
  add_stages(page, summary.json["stages"]);
  page.heading("Plots");
  add_skipped_notice(page, outcome.skipped_plots.size());
  for (const std::string& note : outcome.notes) page.notice(note);
  for (const PlotOutcome& p : plots) add_plot(page, p, folder.path(), "plots/");
  add_paraview_section(page, exported, "paraview/");
  outcome.html = directory / "report.html";
  csv::write_text_atomically(outcome.html, page.html());
  return outcome;
}

}  // namespace dmls::reports
