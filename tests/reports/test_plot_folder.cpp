// Tests of the plot machinery (reports/plot.hpp, reports/gnuplot.hpp): with gnuplot a plot gives a
// PNG and an SVG next to its CSV and script; without it the CSV and script are still written and
// the outcome says why the picture is missing and how to get it; DMLS_GNUPLOT chooses the program.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "csv/text_file.hpp"
#include "reports/gnuplot.hpp"
#include "reports/plot.hpp"

namespace {

namespace fs = std::filesystem;
using dmls::reports::Plot;
using dmls::reports::PlotFolder;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dmls_plot_" + name);
  fs::remove_all(dir);
  return dir;
}

Plot line_plot() {
  dmls::csv::CsvTable table({"time_ms", "temperature_K"});
  for (int i = 0; i < 5; ++i) table.add_row({i * 0.5, 300.0 + 10.0 * i});
  Plot plot;
  plot.name = "line";
  plot.title = "A line";
  plot.data.push_back(dmls::reports::plot_data("line.csv", table));
  plot.commands =
      "  set xlabel \"time (ms)\"\n  plot \"line.csv\" using \"time_ms\":\"temperature_K\" "
      "with lines title \"mean\"\n";
  return plot;
}

TEST(PlotFolder, DrawsPngAndSvgBesideTheTableAndScript) {
  const auto gnuplot = dmls::reports::find_program(DMLS_TEST_GNUPLOT);
  ASSERT_TRUE(gnuplot) << "the tests need gnuplot (scripts/install-deps.sh installs it)";
  const fs::path dir = scratch("drawn");
  const auto outcome = PlotFolder(dir, {gnuplot, "test"}).draw(line_plot());
  EXPECT_TRUE(outcome.drawn) << outcome.problem;
  for (const char* file : {"line.csv", "line.gp", "line.png", "line.svg"}) {
    ASSERT_TRUE(fs::exists(dir / file)) << file;
    EXPECT_GT(fs::file_size(dir / file), 0u) << file;
  }
  EXPECT_NE(dmls::csv::read_text(dir / "line.gp").find("Redo: gnuplot line.gp"), std::string::npos);
  // The drawing is made under a temporary name and renamed: none is left behind ...
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".partial."), std::string::npos) << entry.path();
  }
  // ... and the script alone, as a user reruns it, draws under the final names.
  fs::remove(dir / "line.png");
  const dmls::reports::GnuplotRun redo = dmls::reports::run_gnuplot(*gnuplot, dir, "line.gp");
  EXPECT_EQ(redo.exit_code, 0) << redo.errors;
  EXPECT_TRUE(fs::exists(dir / "line.png"));
}

TEST(PlotFolder, WithoutGnuplotWritesTheTableAndScriptAndSaysWhy) {
  const fs::path dir = scratch("skipped");
  const auto outcome = PlotFolder(dir, {std::nullopt, "'gnuplot' on PATH"}).draw(line_plot());
  EXPECT_FALSE(outcome.drawn);
  EXPECT_NE(outcome.problem.find("gnuplot was not found (looked for 'gnuplot' on PATH)"),
            std::string::npos)
      << outcome.problem;
  EXPECT_NE(outcome.problem.find("apt-get install gnuplot-nox"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "line.csv"));
  EXPECT_TRUE(fs::exists(dir / "line.gp"));
  EXPECT_FALSE(fs::exists(dir / "line.png"));
}

TEST(PlotFolder, AFailingScriptIsReportedWithGnuplotsMessage) {
  const auto gnuplot = dmls::reports::find_program(DMLS_TEST_GNUPLOT);
  ASSERT_TRUE(gnuplot);
  Plot broken = line_plot();
  broken.commands = "  plot \"no_such_file.csv\" using 1:2 with lines\n";
  const auto outcome = PlotFolder(scratch("broken"), {gnuplot, "test"}).draw(broken);
  EXPECT_FALSE(outcome.drawn);
  EXPECT_NE(outcome.problem.find("no_such_file.csv"), std::string::npos) << outcome.problem;
}

TEST(Gnuplot, TheEnvironmentVariableChoosesTheProgram) {
  setenv("DMLS_GNUPLOT", "/nonexistent/gnuplot", 1);
  const auto missing = dmls::reports::find_gnuplot();
  unsetenv("DMLS_GNUPLOT");
  EXPECT_FALSE(missing.path);
  EXPECT_NE(missing.looked_for.find("/nonexistent/gnuplot"), std::string::npos);
}

TEST(GridPlotData, SeparatesScansByBlankLines) {
  dmls::csv::CsvTable table({"a", "b"});
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 3; ++j)
      table.add_row({static_cast<long long>(i), static_cast<long long>(j)});
  }
  EXPECT_EQ(dmls::reports::grid_plot_data("g.csv", table, 3).text,
            "a,b\n0,0\n0,1\n0,2\n\n1,0\n1,1\n1,2\n\n");
}

}  // namespace
