#include "calibration_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "csv/csv_reader.hpp"
#include "csv/text_file.hpp"
#include "reports/display_units.hpp"
#include "reports/html_page.hpp"
#include "reports/plot.hpp"
#include "reports/plot_section.hpp"

namespace dmls::reports {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Histogram bins of a posterior marginal, and draws shown in a pair plot (thinned evenly).
constexpr int kBins = 40;
constexpr std::size_t kPairDraws = 2000;

json read_calibration(const fs::path& directory) {
  const fs::path file = directory / "calibration.json";
  std::ifstream in(file);
  if (!in) throw ReportError(fmt::format("{}: cannot read the file", file.string()));
  try {
    json record = json::parse(in);
    if (record.value("format", std::string()) != "dmls-calibration") {
      throw ReportError(fmt::format("{}: its format is not \"dmls-calibration\"", file.string()));
    }
    return record;
  } catch (const json::exception& bad) {
    throw ReportError(fmt::format("{}: {}", file.string(), bad.what()));
  }
}

std::string shown(double value_si, const std::string& unit) {
  return quantity(value_si, unit, 3);
}

/// Each row's predicted and verified values against the measured one, in units of the row's
/// uncertainty from the measurement: a row within ±2 is reproduced.
Plot parity_plot(const json& record) {
  csv::CsvTable table({"row", "held_out", "predicted", "low", "high", "verified"});
  for (const json& row : record.at("observations")) {
    const double u = row.at("uncertainty"), measured = row.at("measured");
    const double verified =
        row.contains("verification") && row.at("verification").at("simulated").is_number()
            ? (row.at("verification").at("simulated").get<double>() - measured) / u
            : NAN;
    table.add_row({static_cast<long long>(row.at("row").get<int>()),
                   static_cast<long long>(row.at("held_out").get<bool>() ? 1 : 0),
                   (row.at("predicted").get<double>() - measured) / u,
                   (row.at("predictive_95")[0].get<double>() - measured) / u,
                   (row.at("predictive_95")[1].get<double>() - measured) / u, verified});
  }
  Plot plot;
  plot.name = "parity";
  plot.title = "Predicted and verified against measured";
  plot.caption =
      "Each row's prediction at the fitted parameters (black, with its 95 % predictive interval "
      "through the posterior) and the verification run's value (red cross) minus the "
      "measurement, in units of the row's standard uncertainty; held-out rows in orange. Within "
      "the grey band (±2) a row is reproduced.";
  plot.width = 900;
  plot.height = 480;
  plot.data.push_back(plot_data("parity.csv", table));
  plot.commands =
      "  set grid\n  set xlabel \"row\"\n  set ylabel \"(value - measured) / uncertainty\"\n"
      "  set offsets 0.5, 0.5, 0.5, 0.5\n  set xtics 1\n  set key outside bottom center "
      "horizontal\n"
      "  set object rect from graph 0, first -2 to graph 1, first 2 fc rgb \"#dddddd\" fs solid "
      "0.5 noborder behind\n"
      "  plot \"parity.csv\" using \"row\":(column(\"held_out\") == 0 ? column(\"predicted\") : "
      "NaN):\"low\":\"high\" with yerrorbars pt 7 ps 1.2 lc rgb \"#000000\" title \"fitted row, "
      "predicted\", \\\n       \"parity.csv\" using \"row\":(column(\"held_out\") == 1 ? "
      "column(\"predicted\") : NaN):\"low\":\"high\" with yerrorbars pt 7 ps 1.2 lc rgb "
      "\"#ff7f0e\" title \"held-out row, predicted\", \\\n       \"parity.csv\" using "
      "\"row\":\"verified\" with points pt 2 ps 2 lw 2 lc rgb \"#d62728\" title \"verification\"\n";
  return plot;
}

/// The posterior's draws, one column per parameter in its display unit.
struct Draws {
  std::vector<std::string> keys, labels;
  std::vector<std::vector<double>> columns;
};

Draws read_draws(const fs::path& directory, const json& record) {
  const csv::CsvFile draws = csv::CsvFile::read(directory / "posterior.csv");
  Draws d;
  for (const json& p : record.at("parameters")) {
    const std::string key = p.at("key");
    const DisplayUnit unit = display_unit(p.at("unit"));
    d.keys.push_back(key);
    d.labels.push_back(labelled(key, unit));
    std::vector<double> column;
    for (std::size_t r = 0; r < draws.rows(); ++r)
      column.push_back(draws.number(r, key) * unit.scale);
    d.columns.push_back(std::move(column));
  }
  return d;
}

Plot marginals_plot(const Draws& d) {
  Plot plot;
  plot.name = "posterior_marginals";
  plot.title = "The posterior of each parameter";
  plot.caption =
      "Histograms of every kept draw of the posterior (posterior.csv), one panel per parameter, "
      "as densities over the parameter's bounds' part the draws reach.";
  const std::size_t k = d.keys.size();
  plot.width = std::max(500, 380 * static_cast<int>(k));
  plot.height = 380;
  std::string commands = fmt::format(
      "  set grid\n  set style fill solid 0.6\n  set xtics rotate by -30\n"
      "  set multiplot layout 1,{}\n",
      k);
  for (std::size_t j = 0; j < k; ++j) {
    const auto [low, high] = std::minmax_element(d.columns[j].begin(), d.columns[j].end());
    const double width = (*high - *low) / kBins;
    std::vector<double> counts(kBins, 0.0);
    for (const double v : d.columns[j]) {
      const int bin = width > 0 ? std::min(kBins - 1, static_cast<int>((v - *low) / width)) : 0;
      counts[static_cast<std::size_t>(bin)] += 1.0;
    }
    csv::CsvTable table({"value", "density"});
    for (int b = 0; b < kBins; ++b) {
      const double n = static_cast<double>(d.columns[j].size());
      table.add_row({*low + (b + 0.5) * width,
                     width > 0 ? counts[static_cast<std::size_t>(b)] / (n * width) : 0.0});
    }
    const std::string file = fmt::format("marginal_{}.csv", j + 1);
    plot.data.push_back(plot_data(file, table));
    commands += fmt::format(
        "  set xlabel {}\n  set ylabel \"density\"\n  plot \"{}\" using 1:2 with boxes lc rgb "
        "\"#1f77b4\" notitle\n",
        gnuplot_quoted(d.labels[j]), file);
  }
  plot.commands = commands + "  unset multiplot\n";
  return plot;
}

Plot pairs_plot(const Draws& d) {
  const std::size_t k = d.keys.size();
  Plot plot;
  plot.name = "posterior_pairs";
  plot.title = "Pairs of parameters in the posterior";
  plot.caption =
      "Every pair of parameters: the posterior's draws (up to 2000, evenly thinned). A thin "
      "diagonal cloud is a pair the rows cannot tell apart, only a combination of them "
      "(calibration.json `posterior.correlation`).";
  plot.width = 330 * static_cast<int>(k - 1) + 80;
  plot.height = 300 * static_cast<int>(k - 1) + 60;
  csv::CsvTable table(d.keys);
  const std::size_t n = d.columns.front().size();
  const std::size_t every = std::max<std::size_t>(1, n / kPairDraws);
  for (std::size_t r = 0; r < n; r += every) {
    std::vector<csv::CsvCell> row;
    for (std::size_t j = 0; j < k; ++j) row.emplace_back(d.columns[j][r]);
    table.add_row(std::move(row));
  }
  plot.data.push_back(plot_data("pairs.csv", table));
  std::string commands = fmt::format("  set grid\n  set multiplot layout {0},{0}\n", k - 1);
  for (std::size_t row = 1; row < k; ++row) {
    for (std::size_t col = 0; col + 1 < k; ++col) {
      if (col >= row) {
        commands += "  set multiplot next\n";
        continue;
      }
      commands += fmt::format(
          "  set xlabel {}\n  set ylabel {}\n  plot \"pairs.csv\" using {}:{} with dots lc rgb "
          "\"#1f77b4\" notitle\n",
          gnuplot_quoted(d.labels[col]), gnuplot_quoted(d.labels[row]), col + 1, row + 1);
    }
  }
  plot.commands = commands + "  unset multiplot\n";
  return plot;
}

void add_tables(HtmlPage& page, const json& record) {
  page.heading("Parameters");
  std::vector<std::vector<std::string>> rows;
  for (const json& p : record.at("parameters")) {
    const std::string unit = p.at("unit");
    const json& post = p.at("posterior");
    rows.push_back({p.at("key"), shown(p.at("best_fit"), unit),
                    p.at("sd").is_number() ? shown(p.at("sd"), unit) : "-",
                    fmt::format("{} to {}", shown(post.at("interval_95")[0], unit),
                                shown(post.at("interval_95")[1], unit)),
                    fmt::format("{} to {}", shown(p.at("min"), unit), shown(p.at("max"), unit)),
                    p.value("bound", std::string("interior")),
                    fmt::format("{:.0f}", post.at("ess").get<double>()),
                    fmt::format("{:.3f}", post.at("r_hat").get<double>())});
  }
  page.table({"parameter", "best fit", "sd (least squares)", "95 % posterior", "bounds", "at",
              "ESS", "R-hat"},
             rows);
  const json& fit = record.at("fit");
  std::string starts;
  for (const json& chi2 : fit.at("starts_chi2")) {
    starts += fmt::format("{}{:.3g}", starts.empty() ? "" : ", ", chi2.get<double>());
  }
  page.paragraph(fmt::format(
      "chi² {:.3g} on {} degree(s) of freedom; the Jacobian's rank {} of {} parameters; chi² "
      "reached from each least-squares start: {}.",
      fit.at("chi2").get<double>(), fit.at("dof").get<int>(), fit.at("rank").get<int>(),
      record.at("parameters").size(), starts));
  page.heading("Rows");
  rows.clear();
  for (const json& r : record.at("observations")) {
    const std::string unit = r.at("unit");
    std::string verified = "-";
    if (r.contains("verification") && r.at("verification").at("simulated").is_number()) {
      const json& v = r.at("verification");
      verified = fmt::format("{} ({:+.2g} u): {}", shown(v.at("simulated"), unit),
                             v.at("residual_in_uncertainties").get<double>(),
                             v.at("reproduced").get<bool>() ? "reproduced" : "differs");
    }
    rows.push_back(
        {std::to_string(r.at("row").get<int>()), r.at("response"),
         r.at("at").get<std::string>() +
             (r.contains("relative_to") ? " over " + r.at("relative_to").get<std::string>() : ""),
         r.at("held_out").get<bool>() ? "held out" : "fitted",
         fmt::format("{} ± {}", shown(r.at("measured"), unit), shown(r.at("uncertainty"), unit)),
         fmt::format("{} ({} to {})", shown(r.at("predicted"), unit),
                     shown(r.at("predictive_95")[0], unit), shown(r.at("predictive_95")[1], unit)),
         verified, r.value("source", std::string())});
  }
  page.table({"row", "response", "setting", "use", "measured", "predicted (95 %)", "verification",
              "source"},
             rows);
}

}  // namespace

ReportOutcome write_calibration_report(const fs::path& directory, const ReportOptions& options) {
  const json record = read_calibration(directory);
  HtmlPage page(fmt::format("Calibration report: {}", record.value("name", std::string())));
  page.heading("Answer");
  page.bullet_list(record.value("answer", std::vector<std::string>{}));
  add_tables(page, record);
  const PlotFolder folder(directory / "plots", options.gnuplot);
  std::vector<PlotOutcome> plots{folder.draw(parity_plot(record))};
  const Draws draws = read_draws(directory, record);
  plots.push_back(folder.draw(marginals_plot(draws)));
  if (draws.keys.size() >= 2) plots.push_back(folder.draw(pairs_plot(draws)));
  ReportOutcome outcome;
  outcome.skipped_plots = skipped_plots(plots);
  page.heading("Plots");
  add_skipped_notice(page, outcome.skipped_plots.size());
  for (const PlotOutcome& p : plots) add_plot(page, p, folder.path(), "plots/");
  page.paragraph(
      "The design's and the verification's own reports: design/report.html, "
      "verification/report.html.");
  outcome.html = directory / "report.html";
  csv::write_text_atomically(outcome.html, page.html());
  return outcome;
}

}  // namespace dmls::reports
