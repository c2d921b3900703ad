#pragma once
// A plot as the reports draw it: the tables it shows, written as CSV files, and the gnuplot
// commands that draw them, written as NAME.gp beside them, so that `gnuplot NAME.gp` in the plot
// folder redoes NAME.png (cairo) and NAME.svg. PlotFolder writes the three and runs gnuplot.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "csv/csv_table.hpp"
#include "reports/gnuplot.hpp"

namespace dmls::reports {

/// One table a plot reads: its file name in the plot folder and its CSV text.
struct PlotData {
  std::string file;
  std::string text;
};

PlotData plot_data(std::string file, const csv::CsvTable& table);
/// A table on a grid: a blank line after every `scan` rows, as gnuplot's surfaces and contours
/// need (CSV readers skip blank lines).
PlotData grid_plot_data(std::string file, const csv::CsvTable& table, std::size_t scan);
/// A table in blocks of rows, the k-th `block_rows[k]` (> 0) rows long, with a blank line after
/// each: gnuplot's lines break there, so one plot clause draws every block as a line of its own.
PlotData blocked_plot_data(std::string file, const csv::CsvTable& table,
                           const std::vector<std::size_t>& block_rows);

struct Plot {
  std::string name;     ///< file stem: NAME.csv, NAME.gp, NAME.png, NAME.svg
  std::string title;    ///< heading in the report
  std::string caption;  ///< what it shows and how to read it
  std::vector<PlotData> data;
  /// gnuplot commands drawing the plot; run once per terminal (PNG, SVG), after the terminal and
  /// the output file are set. Columns are read by their header names.
  std::string commands;
  int width = 900;  ///< pixels
  int height = 600;
};

/// What became of a plot: its files, or why its picture is missing.
struct PlotOutcome {
  std::string name;
  std::string title;
  std::string caption;
  std::vector<std::string> data_files;
  std::string script;  ///< NAME.gp
  bool drawn = false;
  std::string problem;  ///< why not drawn
};

/// The folder of the plots, and the gnuplot that draws them (none: tables and scripts only).
class PlotFolder {
 public:
  /// Without a gnuplot program the plots' pictures are skipped, each saying where gnuplot was
  /// looked for and how to get it.
  PlotFolder(std::filesystem::path folder, const GnuplotProgram& gnuplot);

  const std::filesystem::path& path() const { return folder_; }
  /// A folder inside this one, drawn by the same gnuplot.
  PlotFolder subfolder(const std::string& name) const;
  PlotOutcome draw(const Plot& plot) const;

 private:
  std::filesystem::path folder_;
  GnuplotProgram gnuplot_;
};

/// `text` as a gnuplot string literal.
std::string gnuplot_quoted(const std::string& text);

}  // namespace dmls::reports
