#include "plot.hpp"

#include <fmt/format.h>

#include <sstream>

#include "csv/text_file.hpp"
#include "reports/gnuplot.hpp"

namespace dmls::reports {

namespace fs = std::filesystem;

namespace {

std::string script_text(const Plot& plot) {
  std::string files;
  for (const PlotData& d : plot.data) files += (files.empty() ? "" : ", ") + d.file;
  // Text is not "enhanced": names such as temperature_cv keep their underscores.
  return fmt::format(
      "# {title}\n"
      "# Redo: gnuplot {name}.gp (in this folder); reads {files}; writes {name}.png and "
      "{name}.svg.\n"
      "set datafile separator comma\n"
      "set datafile columnheaders\n"
      "set datafile missing \"nan\"\n"
      "if (!exists(\"partial\")) partial = \"\"\n"
      "do for [format in \"png svg\"] {{\n"
      "  if (format eq \"png\") {{\n"
      "    set terminal pngcairo size {w},{h} noenhanced font \"Sans,11\"\n"
      "  }} else {{\n"
      "    set terminal svg size {w},{h} dynamic noenhanced font \"Sans,11\" "
      "background rgb \"white\"\n"
      "  }}\n"
      "  set output \"{name}\".partial.\".\".format\n"
      "{commands}"
      "  unset output\n"
      "}}\n",
      fmt::arg("title", plot.title), fmt::arg("name", plot.name), fmt::arg("files", files),
      fmt::arg("w", plot.width), fmt::arg("h", plot.height), fmt::arg("commands", plot.commands));
}

bool non_empty(const fs::path& file) {
  return fs::exists(file) && fs::file_size(file) > 0;
}

}  // namespace

PlotFolder::PlotFolder(fs::path folder, const GnuplotProgram& gnuplot)
    : folder_(std::move(folder)), gnuplot_(gnuplot) {
  fs::create_directories(folder_);
}

PlotFolder PlotFolder::subfolder(const std::string& name) const {
  return PlotFolder(folder_ / name, gnuplot_);
}

PlotOutcome PlotFolder::draw(const Plot& plot) const {
  PlotOutcome outcome{plot.name, plot.title, plot.caption, {}, plot.name + ".gp", false, {}};
  for (const PlotData& d : plot.data) {
    csv::write_text_atomically(folder_ / d.file, d.text);
    outcome.data_files.push_back(d.file);
  }
  csv::write_text_atomically(folder_ / outcome.script, script_text(plot));
  for (const char* extension : {".png", ".svg"}) fs::remove(folder_ / (plot.name + extension));
  if (!gnuplot_.path) {
    outcome.problem = fmt::format("gnuplot was not found (looked for {}); {}", gnuplot_.looked_for,
                                  kGnuplotInstallHint);
    return outcome;
  }
  const GnuplotRun run =
      run_gnuplot(*gnuplot_.path, folder_, outcome.script, "partial = \".partial\"");
  // gnuplot draws into NAME.partial.EXT here (the script alone, as a user reruns it, draws
  // NAME.EXT); only a finished drawing takes the name the report uses, so an interrupted run
  // never leaves half an image under it.
  outcome.drawn = run.exit_code == 0;
  for (const char* extension : {"png", "svg"}) {
    const fs::path partial = folder_ / fmt::format("{}.partial.{}", plot.name, extension);
    outcome.drawn = outcome.drawn && non_empty(partial);
    if (outcome.drawn) fs::rename(partial, folder_ / fmt::format("{}.{}", plot.name, extension));
  }
  if (!outcome.drawn) {
    outcome.problem = fmt::format("gnuplot {} failed (exit code {}): {}", outcome.script,
                                  run.exit_code, run.errors);
  }
  return outcome;
}

PlotData plot_data(std::string file, const csv::CsvTable& table) {
  std::ostringstream text;
  table.write(text);
  return {std::move(file), text.str()};
}

PlotData grid_plot_data(std::string file, const csv::CsvTable& table, std::size_t scan) {
  return blocked_plot_data(std::move(file), table,
                           std::vector<std::size_t>(table.rows() / scan, scan));
}

PlotData blocked_plot_data(std::string file, const csv::CsvTable& table,
                           const std::vector<std::size_t>& block_rows) {
  const std::string text = plot_data({}, table).text;
  std::string blocked;
  std::size_t row = 0;  // data rows copied; the header is line 0
  std::size_t block = 0, block_end = block_rows.empty() ? 0 : block_rows[0];
  for (std::size_t start = 0, line = 0, end; start < text.size(); start = end + 1, ++line) {
    end = text.find('\n', start);
    blocked += text.substr(start, end - start + 1);
    if (line == 0) continue;
    if (++row == block_end) {
      blocked += '\n';
      if (++block < block_rows.size()) block_end += block_rows[block];
    }
  }
  return {std::move(file), blocked};
}

std::string gnuplot_quoted(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

}  // namespace dmls::reports
