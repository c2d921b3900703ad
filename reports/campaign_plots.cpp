#include "campaign_plots.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "reports/plot_style.hpp"
#include "reports/simulation_plots.hpp"
#include "reports/zero_contour.hpp"

namespace dmls::reports {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct KindStyle {
  const char* kind;
  const char* style;
};
// Design points, points added by refinement, and the verification run look different everywhere.
constexpr KindStyle kKindStyles[] = {
    {"design", "pt 7 ps 1.0 lc rgb \"#1f77b4\""},
    {"refinement", "pt 9 ps 1.3 lc rgb \"#ff7f0e\""},
    {"verification", "pt 3 ps 2.2 lw 2 lc rgb \"#d62728\""},
};

/// How the captions explain the markers of kKindStyles.
constexpr const char* kKindLegend =
    " Blue dots: design points; orange triangles: points added by refinement; red crosses: the "
    "verification run.";

/// Room around the points so that none sits on the frame.
constexpr const char* kScatterMargins =
    "  set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n";

/// Defines at(c, o): column c where the kind is o, else NaN (not drawn).
constexpr const char* kKindFilter = "  at(c, o) = strcol(\"kind\") eq o ? column(c) : NaN\n";

std::vector<std::string> kinds_present(const CampaignFiles& files) {
  std::vector<std::string> present;
  for (const KindStyle& s : kKindStyles) {
    for (const std::size_t r : files.done_rows()) {
      if (files.kind(r) == s.kind) {
        present.emplace_back(s.kind);
        break;
      }
    }
  }
  return present;
}

/// One plot clause per kind that occurs: x from column `x`, y from column `y`.
std::string kind_clauses(const CampaignFiles& files, const std::string& data, const std::string& x,
                         const std::string& y, bool titled) {
  std::string clauses;
  for (const std::string& kind : kinds_present(files)) {
    const auto style = std::find_if(std::begin(kKindStyles), std::end(kKindStyles),
                                    [&](const KindStyle& s) { return kind == s.kind; });
    clauses += fmt::format("{}{} using {}:(at({}, \"{}\")) with points {} {}",
                           clauses.empty() ? "" : ", \\\n       ", gnuplot_quoted(data),
                           gnuplot_quoted(x), gnuplot_quoted(y), kind, style->style,
                           titled ? "title \"" + kind + " points\"" : "notitle");
  }
  return clauses;
}

/// Tic marks every 1, 2 or 5 times a power of ten, about four over [low, high]: gnuplot's own
/// choice crowds the narrow panels of the multiplots with overlapping numbers.
std::string tics(const char* axis, double low, double high) {
  const double range = high - low;
  if (!(range > 0.0) || !std::isfinite(range)) return fmt::format("  set {}tics autofreq\n", axis);
  const double raw = range / 4.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (const double m : {2.0, 5.0, 10.0}) {
    if (step < raw) step = m * power;
  }
  return fmt::format("  set {}tics {:.6g}\n", axis, step);
}

/// The axis spans exactly the factor's design range: gnuplot's rounding to tics leaves blank
/// strips beyond the surrogate's tables.
std::string factor_range(const CampaignFiles& files, std::size_t j, const char* axis) {
  const double scale = files.factor_unit(j).scale;
  return fmt::format("  set {}range [{:.9g}:{:.9g}]\n", axis, files.factors[j].min * scale,
                     files.factors[j].max * scale);
}

std::string factor_tics(const CampaignFiles& files, std::size_t j, const char* axis) {
  const double scale = files.factor_unit(j).scale;
  return tics(axis, files.factors[j].min * scale, files.factors[j].max * scale);
}

std::string response_tics(const CampaignFiles& files, std::size_t k) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const std::size_t r : files.done_rows()) {
    const double v = files.results.number(r, files.responses[k]) * files.response_unit(k).scale;
    if (!std::isfinite(v)) continue;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  return tics("y", low, high);
}

/// Whether the points need a key: only when more than one kind occurs.
bool several_kinds(const CampaignFiles& files) {
  return kinds_present(files).size() > 1;
}

std::string factor_label(const CampaignFiles& files, std::size_t j) {
  return labelled(files.factors[j].key, files.factor_unit(j));
}

std::string response_label(const CampaignFiles& files, std::size_t k) {
  return labelled(files.responses[k], files.response_unit(k));
}

/// Every finished point: id, kind, factors and responses in display units.
PlotData points_data(const CampaignFiles& files) {
  std::vector<std::string> header{"id", "kind"};
  for (const CampaignFactor& f : files.factors) header.push_back(f.key);
  for (const std::string& r : files.responses) header.push_back(r);
  csv::CsvTable table(header);
  for (const std::size_t row : files.done_rows()) {
    std::vector<csv::CsvCell> cells{static_cast<long long>(files.results.number(row, "id")),
                                    files.kind(row)};
    for (std::size_t j = 0; j < files.factors.size(); ++j) {
      cells.push_back(files.results.number(row, files.factors[j].key) * files.factor_unit(j).scale);
    }
    for (std::size_t k = 0; k < files.responses.size(); ++k) {
      cells.push_back(files.results.number(row, files.responses[k]) * files.response_unit(k).scale);
    }
    table.add_row(std::move(cells));
  }
  return plot_data("points.csv", table);
}

std::string panel_labels(const std::string& x, const std::string& y) {
  return fmt::format("  set xlabel {}\n  set ylabel {}\n", gnuplot_quoted(x), gnuplot_quoted(y));
}

std::optional<std::size_t> factor_index(const CampaignFiles& files, const std::string& key) {
  for (std::size_t j = 0; j < files.factors.size(); ++j) {
    if (files.factors[j].key == key) return j;
  }
  return std::nullopt;
}

std::optional<double> optimum_value(const std::vector<std::pair<std::string, double>>& optimum,
                                    const std::string& key) {
  for (const auto& [name, value] : optimum) {
    if (name == key) return value;
  }
  return std::nullopt;
}

/// "laser.power = 100 W, laser.speed = 800 mm/s" of the point in `row`.
std::string factor_values(const CampaignFiles& files, std::size_t row) {
  std::string text;
  for (std::size_t j = 0; j < files.factors.size(); ++j) {
    const DisplayUnit unit = files.factor_unit(j);
    text += fmt::format("{}{} = {:.4g}{}{}", text.empty() ? "" : ", ", files.factors[j].key,
                        files.results.number(row, files.factors[j].key) * unit.scale,
                        unit.unit.empty() ? "" : " ", unit.unit);
  }
  return text;
}

}  // namespace

Plot design_matrix_plot(const CampaignFiles& files) {
  const std::size_t k = files.factors.size();
  Plot plot;
  plot.name = "design_matrix";
  plot.title = "The design: every pair of factors";
  plot.caption =
      "Each panel shows the finished points over two factors; the diagonal shows each factor's "
      "values on their own (a Latin hypercube puts one point in each of n equal intervals).";
  plot.caption += kKindLegend;
  plot.width = 330 * static_cast<int>(k) + 80;
  plot.height = 300 * static_cast<int>(k) + 60;
  plot.data.push_back(points_data(files));
  std::string c = std::string(kKindFilter) + kScatterMargins + "  set grid\n" +
                  fmt::format("  set multiplot layout {0},{0}\n", k);
  for (std::size_t row = 0; row < k; ++row) {
    for (std::size_t col = 0; col < k; ++col) {
      c += factor_tics(files, col, "x");
      if (row == col) {
        c += panel_labels(factor_label(files, col), "") +
             "  set yrange [0:1]\n  unset ytics\n  set key off\n" +
             fmt::format(
                 "  plot \"points.csv\" using {}:(0.5) with points pt 7 lc rgb "
                 "\"#1f77b4\" notitle\n",
                 gnuplot_quoted(files.factors[col].key)) +
             "  set autoscale y\n";
      } else {
        c += factor_tics(files, row, "y") +
             panel_labels(factor_label(files, col), factor_label(files, row)) +
             "  set key off\n  plot " +
             kind_clauses(files, "points.csv", files.factors[col].key, files.factors[row].key,
                          false) +
             "\n";
      }
    }
  }
  plot.commands = c + "  unset multiplot\n";
  return plot;
}

Plot response_factor_plot(const CampaignFiles& files, std::size_t response) {
  const std::size_t k = files.factors.size();
  const std::string& name = files.responses[response];
  Plot plot;
  plot.name = "response_" + name;
  plot.title = fmt::format("{} against each factor", name);
  plot.caption = fmt::format(
      "{} of every finished point against each factor in turn (the other factors vary too, so "
      "the scatter is the effect of this factor plus that of the others).{}",
      response_label(files, response), kKindLegend);
  plot.width = std::max(500, 380 * static_cast<int>(k));
  plot.height = 420;
  plot.data.push_back(points_data(files));
  std::string c = std::string(kKindFilter) + kScatterMargins + "  set grid\n" +
                  fmt::format("  set multiplot layout 1,{}\n", k);
  const bool keyed = several_kinds(files);
  c += response_tics(files, response);
  for (std::size_t j = 0; j < k; ++j) {
    c += factor_tics(files, j, "x") +
         panel_labels(factor_label(files, j), response_label(files, response)) +
         (j == 0 && keyed ? "  set key top left opaque box\n" : "  set key off\n") + "  plot " +
         kind_clauses(files, "points.csv", files.factors[j].key, name, j == 0 && keyed) + "\n";
  }
  plot.commands = c + "  unset multiplot\n";
  return plot;
}

std::vector<ChosenPoint> chosen_points(const CampaignFiles& files) {
  std::vector<ChosenPoint> chosen;
  // A point once for each thing it is chosen for, however many replicate runs it has.
  const auto choose = [&chosen](int id, std::string label) {
    if (std::none_of(chosen.begin(), chosen.end(),
                     [&](const ChosenPoint& p) { return p.id == id && p.label == label; })) {
      chosen.push_back({id, std::move(label)});
    }
  };
  const std::vector<std::size_t> done = files.done_rows();
  const auto objective =
      files.intent.objective ? files.response_index(*files.intent.objective) : std::nullopt;
  if (objective && !done.empty()) {
    const std::string& name = files.responses[*objective];
    std::size_t best = done.front(), worst = done.front();
    for (const std::size_t r : done) {
      const double v = files.results.number(r, name);
      const bool better = files.intent.maximize ? v > files.results.number(best, name)
                                                : v < files.results.number(best, name);
      const bool worse = files.intent.maximize ? v < files.results.number(worst, name)
                                               : v > files.results.number(worst, name);
      if (better) best = r;
      if (worse) worst = r;
    }
    choose(files.id(best), "best " + name);
    if (worst != best) choose(files.id(worst), "worst " + name);
  }
  for (const std::size_t r : done) {
    if (files.kind(r) == "verification") choose(files.id(r), "verification");
  }
  // A study without an objective (the reference model's two-level studies) compares its few
  // points with each other: each gets a colour and its factor values as the label.
  if (chosen.empty()) {
    for (const std::size_t r : done) choose(files.id(r), factor_values(files, r));
    if (chosen.size() > std::size(plot_style::kLineColours)) chosen.clear();
  }
  return chosen;
}

Plot point_temperatures_plot(const CampaignFiles& files, const std::vector<ChosenPoint>& chosen) {
  csv::CsvTable table({"point", "replicate", "time_ms", "mean_temperature_K"});
  std::vector<std::size_t> run_rows;  // one block per run (a point on one replicate bed)
  bool others = false;
  for (const std::size_t row : files.done_rows()) {
    const int id = files.id(row);
    const int replicate = files.replicate(row);
    const fs::path series = files.record_directory(id, replicate) / "timeseries.csv";
    if (!fs::exists(series)) continue;
    const csv::CsvFile history = csv::CsvFile::read(series);
    const std::vector<std::size_t> rows = thermal_rows(history);
    if (rows.empty()) continue;
    for (const std::size_t r : rows) {
      table.add_row({static_cast<long long>(id), static_cast<long long>(replicate),
                     history.number(r, "time") * 1e3, history.number(r, "mean_temperature")});
    }
    run_rows.push_back(rows.size());
    others = others || std::none_of(chosen.begin(), chosen.end(),
                                    [&](const ChosenPoint& p) { return p.id == id; });
  }
  Plot plot;
  plot.name = "point_temperatures";
  plot.title = "Mean bed temperature of every point";
  plot.caption =
      "Mean temperature of the whole bed against process time over the laser and hold stages, "
      "one line per finished run (grey; with replicates, one per replicate bed), the chosen "
      "points in colour. The laser stage lasts longer at lower scan speed, so the curves turn at "
      "different times.";
  // Each run is a block of its own: one clause draws every run of a selection and gnuplot reads
  // the file once for it (a clause per run read it once per run: 53 s for 96 runs).
  plot.data.push_back(blocked_plot_data("point_temperatures.csv", table, run_rows));
  std::string chosen_test;
  for (const ChosenPoint& p : chosen) {
    chosen_test +=
        fmt::format("{}column(\"point\") == {}", chosen_test.empty() ? "" : " || ", p.id);
  }
  std::vector<std::string> clauses;
  if (others) {
    clauses.push_back(fmt::format(
        "\"point_temperatures.csv\" using \"time_ms\":({}column(\"mean_temperature_K\")) with "
        "lines lw 1 lc rgb \"#bbbbbb\" title \"other points\"",
        chosen_test.empty() ? "" : "(" + chosen_test + ") ? NaN : "));
  }
  for (std::size_t n = 0; n < chosen.size(); ++n) {
    clauses.push_back(fmt::format(
        "\"point_temperatures.csv\" using \"time_ms\":(column(\"point\") == {} ? "
        "column(\"mean_temperature_K\") : NaN) with lines lw 2.5 lc rgb \"{}\" title {}",
        chosen[n].id, plot_style::kLineColours[n % std::size(plot_style::kLineColours)],
        gnuplot_quoted(fmt::format("point {} ({})", chosen[n].id, chosen[n].label))));
  }
  plot.commands =
      "  set xlabel \"time (ms)\"\n  set ylabel \"mean bed temperature (K)\"\n"
      "  set grid\n  set key bottom right opaque box\n  plot " +
      fmt::format("{}", fmt::join(clauses, ", \\\n       ")) + "\n";
  return plot;
}

/// The stage of the campaign a row belongs to: "design", "round <k>" or "verification".
std::string stage_of(const CampaignFiles& files, std::size_t row) {
  const std::string& kind = files.kind(row);
  return kind == "refinement" ? fmt::format("round {}", files.round(row)) : kind;
}

/// Above the history, each stage's name over its points, dotted lines between the stages.
std::string stage_markers(const CampaignFiles& files) {
  const std::vector<std::size_t> rows = files.done_rows();
  std::string commands;
  std::size_t first = 0;
  for (std::size_t n = 1; n <= rows.size(); ++n) {
    if (n < rows.size() && stage_of(files, rows[n]) == stage_of(files, rows[first])) continue;
    // Runs are numbered from 1, so the stage of rows first..n-1 spans runs first+1..n.
    commands += fmt::format("  set label {} at first {:.1f}, graph 1 center offset 0,0.8\n",
                            gnuplot_quoted(stage_of(files, rows[first])), (first + 1 + n) / 2.0);
    if (first > 0) {
      commands += fmt::format(
          "  set arrow from first {0:.1f}, graph 0 to first {0:.1f}, graph 1 nohead dt 3 lc rgb "
          "\"#888888\"\n",
          first + 0.5);
    }
    first = n;
  }
  return commands;
}

/// Whether the point of `row` meets every constraint whose response results.csv holds (the
/// constraints are named "<response> >= limit" or "<response> <= limit").
bool meets_constraints(const CampaignFiles& files, std::size_t row,
                       const std::vector<OptimumConstraint>& constraints) {
  for (const OptimumConstraint& c : constraints) {
    const std::string response = c.name.substr(0, c.name.find(' '));
    if (!files.results.has_column(response)) continue;
    const double value = files.results.number(row, response);
    if (!(c.relation == "at_most" ? value <= c.limit : value >= c.limit)) return false;
  }
  return true;
}

/// "build_rate ≥ 80 mm²/s, energy_density ≤ 30 J/mm³" of the constraints, for a caption, in
/// each response's display unit (SI in stores that do not record the unit).
std::string constraint_list(const std::vector<OptimumConstraint>& constraints) {
  std::string list;
  for (const OptimumConstraint& c : constraints) {
    list += fmt::format("{}{} {} {}", list.empty() ? "" : ", ", c.response,
                        c.relation == "at_most" ? "≤" : "≥", quantity(c.limit, c.unit, 4));
  }
  return list;
}

Plot objective_history_plot(const CampaignFiles& files, std::size_t objective, bool maximize,
                            const std::vector<OptimumConstraint>& constraints) {
  const std::string& name = files.responses[objective];
  const double scale = files.response_unit(objective).scale;
  csv::CsvTable table({"run", "id", "kind", "stage", name, "feasible", "best_so_far"});
  double best = kNaN;
  long long run = 0;
  for (const std::size_t row : files.done_rows()) {
    const double value = files.results.number(row, name) * scale;
    const bool feasible = meets_constraints(files, row, constraints);
    if (feasible && std::isfinite(value) &&
        (!std::isfinite(best) || (maximize ? value > best : value < best))) {
      best = value;
    }
    table.add_row({++run, static_cast<long long>(files.results.number(row, "id")), files.kind(row),
                   stage_of(files, row), value, static_cast<long long>(feasible), best});
  }
  Plot plot;
  plot.name = "objective_history";
  plot.title = fmt::format("Optimisation history: {}", name);
  plot.caption = fmt::format(
      "The objective {} ({}) of each finished point in the order of the store: the design "
      "points, then the points each refinement round added, then the verification run (named "
      "above the plot), and the best value so far{}.{}",
      name, maximize ? "maximised" : "minimised",
      constraints.empty()
          ? std::string()
          : fmt::format(" among the points that meet the constraints ({}; "
                        "the column feasible of objective_history.csv says which do)",
                        constraint_list(constraints)),
      kKindLegend);
  plot.data.push_back(plot_data("objective_history.csv", table));
  plot.commands =
      std::string(kKindFilter) + kScatterMargins +
      panel_labels("point, in run order", response_label(files, objective)) + "  set tmargin 3\n" +
      stage_markers(files) +
      "  set grid\n  set key outside bottom center horizontal\n  plot "
      "\"objective_history.csv\" using \"run\":\"best_so_far\" with steps lw 2 lc rgb "
      "\"#555555\" title \"best so far\", \\\n       " +
      kind_clauses(files, "objective_history.csv", "run", name, true) +
      (constraints.empty() ? std::string()
                           : fmt::format(", \\\n       \"objective_history.csv\" using \"run\":"
                                         "(column(\"feasible\") == 0 ? column({}) : 1/0) with "
                                         "points pt 6 ps 2.2 lw 1.5 lc rgb \"#d62728\" title "
                                         "\"breaks a constraint\"",
                                         gnuplot_quoted(name))) +
      "\n";
  return plot;
}

/// The zero line of a margin on the grid xs × ys (x in the outer loop) as segments separated by
/// blank lines, which gnuplot draws as separate lines.
PlotData boundary_data(const std::string& file, const std::vector<double>& xs,
                       const std::vector<double>& ys, const std::vector<double>& margins) {
  std::string text = "x,y\n";
  for (const Segment& s : zero_contour(xs, ys, margins)) {
    text += fmt::format("{:.17g},{:.17g}\n{:.17g},{:.17g}\n\n", s[0], s[1], s[2], s[3]);
  }
  return {file, text};
}

/// Holds predictions inside a response's range and counts those it moved.
class RangeClip {
 public:
  explicit RangeClip(const ResponseRange& range) : range_(range) {}
  /// `value` (SI) inside the range; `counted` values that left it are counted.
  double operator()(double value, bool counted = true) {
    double held = value;
    if (range_.minimum && held < *range_.minimum) held = *range_.minimum;
    if (range_.maximum && held > *range_.maximum) held = *range_.maximum;
    if (counted && held != value) ++clipped_;
    if (counted) ++seen_;
    return held;
  }
  /// The caption's sentence on what was clipped, empty when nothing was.
  std::string note(const std::string& name, const std::string& where,
                   const DisplayUnit& unit) const {
    if (clipped_ == 0) return "";
    const auto bound = [&](const std::optional<double>& b) {
      return b ? fmt::format("{:g}", *b * unit.scale) : std::string("none");
    };
    return fmt::format(
        " The surrogate's mean leaves the range {} can take, [{}, {}]{}, over {:.0f} % of {}: it "
        "is drawn at the bound there.",
        name, bound(range_.minimum), bound(range_.maximum),
        unit.unit.empty() || unit.unit == "1" ? "" : " " + unit.unit,
        100.0 * static_cast<double>(clipped_) /
            static_cast<double>(std::max<std::size_t>(seen_, 1)),
        where);
  }

 private:
  ResponseRange range_;
  std::size_t clipped_ = 0, seen_ = 0;
};

std::optional<Plot> surrogate_map_plot(const CampaignFiles& files, std::size_t response,
                                       const std::vector<std::pair<std::string, double>>& optimum,
                                       const ResponseRange& range) {
  const std::string& name = files.responses[response];
  const fs::path grid_file =
      analysis_file(files.directory, fmt::format("surrogate_grid_{}.csv", name));
  if (!fs::exists(grid_file)) return std::nullopt;
  const csv::CsvFile grid = csv::CsvFile::read(grid_file);
  const bool constrained = grid.header().size() == 5 && grid.header()[4] == "margin";
  if ((grid.header().size() != 4 && !constrained) || grid.rows() == 0) {
    throw std::runtime_error(fmt::format(
        "{}: expected the columns <factor A>,<factor B>,mean,sd[,margin]", grid_file.string()));
  }
  const std::string a = grid.header()[0], b = grid.header()[1];
  const auto ja = factor_index(files, a), jb = factor_index(files, b);
  if (!ja || !jb) {
    throw std::runtime_error(
        fmt::format("{}: {} or {} is not a factor of the campaign", grid_file.string(), a, b));
  }
  const double sa = files.factor_unit(*ja).scale, sb = files.factor_unit(*jb).scale;
  const double sr = files.response_unit(response).scale;
  std::size_t scan = 1;
  while (scan < grid.rows() && grid.number(scan, a) == grid.number(0, a)) ++scan;
  csv::CsvTable table({a, b, "mean", "sd", "margin"});
  double lowest = std::numeric_limits<double>::infinity();
  RangeClip clip(range);
  std::size_t excluded = 0;
  std::vector<double> xs, ys, margins;
  for (std::size_t r = 0; r < grid.rows(); ++r) {
    const double mean = clip(grid.number(r, "mean")) * sr;
    lowest = std::min(lowest, mean);
    const double margin = constrained ? grid.number(r, "margin") : 1.0;
    if (margin < 0.0) ++excluded;
    if (r % scan == 0) xs.push_back(grid.number(r, a) * sa);
    if (r < scan) ys.push_back(grid.number(r, b) * sb);
    margins.push_back(margin);
    table.add_row(
        {grid.number(r, a) * sa, grid.number(r, b) * sb, mean, grid.number(r, "sd") * sr, margin});
  }
  Plot plot;
  plot.name = "surrogate_map_" + name;
  plot.title = fmt::format("Response surface of {}", name);
  plot.caption = fmt::format(
      "The surrogate's mean prediction of {} over {} and {}, the two factors it depends on most "
      "(colour and contour lines; any other factor held at {}), with every finished point "
      "wherever its other factors lie{}.",
      response_label(files, response), a, b,
      optimum.empty() ? "the centre of the design space" : "the optimum",
      optimum.empty() ? "" : " and the optimum (cyan cross)");
  plot.caption += clip.note(name, "the map", files.response_unit(response));
  if (excluded > 0) {
    plot.caption += fmt::format(
        " Grey crosses: settings the optimisation's constraints exclude ({:.0f} % of the map, "
        "judged on the surrogates and exact formulas at the held values of the other factors); "
        "dashed line: the constraints' boundary.",
        100.0 * static_cast<double>(excluded) / static_cast<double>(grid.rows()));
  }
  plot.width = 900;
  plot.height = 700;
  const std::string data = "surrogate_map_" + name + ".csv";
  plot.data.push_back(grid_plot_data(data, table, scan));
  plot.data.push_back(points_data(files));
  // Points sit on the lowest level of the map so the view's z range never clips them; a black
  // rim keeps the white dots visible on the palette's light end.
  std::string markers = fmt::format(
      ", \\\n       \"points.csv\" using {0}:{1}:({2:.17g}) with points pt 7 ps 1.4 lc rgb "
      "\"#000000\" nocontours title \"finished points\", \\\n       \"points.csv\" using "
      "{0}:{1}:({2:.17g}) with points pt 7 ps 0.9 lc rgb \"#ffffff\" nocontours notitle",
      gnuplot_quoted(a), gnuplot_quoted(b), lowest);
  const auto oa = optimum_value(optimum, a), ob = optimum_value(optimum, b);
  if (oa && ob) {
    csv::CsvTable best({a, b});
    best.add_row({*oa * sa, *ob * sb});
    plot.data.push_back(plot_data("optimum_" + name + ".csv", best));
    markers += fmt::format(
        ", \\\n       \"optimum_{}.csv\" using {}:{}:({:.17g}) with points pt 3 ps 3 lw 3 lc rgb "
        "\"#00e5ff\" nocontours title \"optimum\"",
        name, gnuplot_quoted(a), gnuplot_quoted(b), lowest);
  }
  if (excluded > 0) {
    plot.data.push_back(boundary_data("boundary_" + name + ".csv", xs, ys, margins));
    markers += fmt::format(
        ", \\\n       \"{0}\" every 2:2 using 1:2:($5 < 0 ? {1:.17g} : NaN) with points pt 2 "
        "ps 0.8 lw 1.5 lc rgb \"#9a9a9a\" nocontours title \"excluded\", \\\n       "
        "\"boundary_{2}.csv\" using 1:2:({1:.17g}) with lines dt 2 lw 3 lc rgb \"#00e5ff\" "
        "nocontours title \"constraint boundary\"",
        data, lowest, name);
  }
  plot.commands =
      std::string(plot_style::kTemperaturePalette) +
      "  set view map\n  set pm3d at b\n  set contour base\n"
      "  set cntrparam levels auto 10\n  set cntrlabel onecolor\n" +
      panel_labels(factor_label(files, *ja), factor_label(files, *jb)) +
      factor_range(files, *ja, "x") + factor_range(files, *jb, "y") +
      fmt::format("  set cblabel {}\n", gnuplot_quoted(response_label(files, response))) +
      // Below the map the key covers neither points nor contours.
      "  set bmargin 7\n  set key at screen 0.45, 0.06 center center horizontal maxrows 2\n"
      "  splot \"" +
      data +
      "\" using 1:2:3 with pm3d notitle nocontours, \\\n"
      "        \"\" using 1:2:3 with lines nosurface lc rgb \"#222222\" notitle" +
      markers + "\n";
  return plot;
}

/// Each point's mean over its replicates (points.csv) of two responses, with the point's kind.
PlotData point_means_data(const CampaignFiles& files, std::size_t x, std::size_t y) {
  const csv::CsvFile means = csv::CsvFile::read(files.directory / "points.csv");
  const std::string& xs = files.responses[x];
  const std::string& ys = files.responses[y];
  csv::CsvTable table({"kind", xs, ys});
  for (std::size_t r = 0; r < means.rows(); ++r) {
    if (!(means.number(r, "n") > 0)) continue;
    table.add_row({means.text(r, "kind"),
                   means.number(r, xs + "_mean") * files.response_unit(x).scale,
                   means.number(r, ys + "_mean") * files.response_unit(y).scale});
  }
  return plot_data("point_means.csv", table);
}

std::optional<Plot> trade_off_plot(const CampaignFiles& files, const OptimumRecord& optimum,
                                   const ResponseRange& range) {
  if (!optimum.trade_off) return std::nullopt;
  const TradeOffRecord& trade = *optimum.trade_off;
  const fs::path front_file = analysis_file(files.directory, "pareto.csv");
  if (!fs::exists(front_file)) return std::nullopt;
  const csv::CsvFile front = csv::CsvFile::read(front_file);
  const auto objective =
      std::find(files.responses.begin(), files.responses.end(), optimum.objective);
  const auto traded = std::find(files.responses.begin(), files.responses.end(), trade.response);
  if (front.rows() == 0 || objective == files.responses.end() || traded == files.responses.end()) {
    return std::nullopt;
  }
  const std::size_t ko = static_cast<std::size_t>(objective - files.responses.begin());
  const std::size_t kt = static_cast<std::size_t>(traded - files.responses.begin());
  const double so = files.response_unit(ko).scale, st = files.response_unit(kt).scale;
  csv::CsvTable table({trade.response, optimum.objective, "low", "high"});
  RangeClip clip(range);
  for (std::size_t r = 0; r < front.rows(); ++r) {
    const double mean = front.number(r, optimum.objective);
    const double band = 2.0 * front.number(r, optimum.objective + "_sd");
    table.add_row({front.number(r, trade.response) * st, mean * so, clip(mean - band, false) * so,
                   clip(mean + band, false) * so});
  }
  csv::CsvTable chosen({trade.response, optimum.objective});
  chosen.add_row({trade.at_optimum * st, optimum.objective_value * so});

  std::string limits, shading;
  std::vector<OptimumConstraint> kept;
  for (const OptimumConstraint& c : optimum.constraints) {
    if (c.response != trade.response) kept.push_back(c);
  }
  for (const OptimumConstraint& c : optimum.constraints) {
    if (c.response != trade.response) continue;
    const double at = c.limit * st;
    limits += fmt::format("{}{} {} {}", limits.empty() ? "" : " and ",
                          c.relation == "at_least" ? "at least" : "at most", rounded(at, 4),
                          files.response_unit(kt).unit);
    const std::string from = c.relation == "at_least" ? std::string("graph 0, graph 0")
                                                      : fmt::format("first {:.17g}, graph 0", at);
    const std::string to = c.relation == "at_least" ? fmt::format("first {:.17g}, graph 1", at)
                                                    : std::string("graph 1, graph 1");
    shading += fmt::format(
        "  set object rect from {0} to {1} fc rgb \"#bbbbbb\" fs transparent solid 0.35 "
        "noborder behind\n  set arrow from first {2:.17g}, graph 0 to first {2:.17g}, graph 1 "
        "nohead dt 2 lw 2 lc rgb \"#333333\" front\n",
        from, to, at);
  }
  Plot plot;
  plot.name = "trade_off";
  plot.title = fmt::format("The trade-off: {} against {}", optimum.objective, trade.response);
  plot.caption = fmt::format(
      "Black line: the best {} the surrogates predict at each level of {} ({} is better), with "
      "the band of ±2σ of one run, held inside the values the response can take "
      "(tables/pareto.csv; each point of the line is an optimum with {} held at least as good "
      "as its level). Markers: each finished point's mean over its replicate beds "
      "(points.csv). Cyan star: the recommended settings{}.{}{}",
      response_label(files, ko), response_label(files, kt),
      trade.sense == "maximize" ? "more" : "less", trade.response,
      limits.empty() ? ""
                     : fmt::format(", which meet the limit on {} ({})", trade.response, limits),
      limits.empty() ? ""
                     : " Grey: the side of that limit the campaign excludes; the front goes "
                       "past it to show what the limit costs.",
      kKindLegend);
  if (!kept.empty()) {
    plot.caption += fmt::format(
        " The front keeps the campaign's other constraints ({}) and ends where they bind.",
        constraint_list(kept));
  }
  plot.width = 900;
  plot.height = 600;
  plot.data.push_back(plot_data("pareto.csv", table));
  plot.data.push_back(plot_data("recommended.csv", chosen));
  plot.data.push_back(point_means_data(files, kt, ko));
  plot.commands =
      std::string(kKindFilter) + kScatterMargins + shading +
      panel_labels(response_label(files, kt), response_label(files, ko)) +
      "  set grid\n  set key outside bottom center horizontal\n  plot \"pareto.csv\" using 1:3:4 "
      "with filledcurves fc rgb \"#999999\" fs transparent solid 0.3 noborder title \"±2σ of "
      "one run\", \\\n       \"pareto.csv\" using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb "
      "\"#000000\" title \"front (surrogates)\", \\\n       " +
      kind_clauses(files, "point_means.csv", trade.response, optimum.objective, true) +
      ", \\\n       \"recommended.csv\" using 1:2 with points pt 3 ps 3.5 lw 3 lc rgb "
      "\"#00b8d4\" title \"recommended\"\n";
  return plot;
}

/// One panel per factor side by side.
static void lay_out_factor_panels(Plot& plot, const std::string& panels, std::size_t count) {
  plot.width = std::max(500, 380 * static_cast<int>(count));
  plot.height = 420;
  plot.commands = fmt::format("  set grid\n  set multiplot layout 1,{}\n", count) + panels +
                  "  unset multiplot\n";
}

std::optional<Plot> surrogate_slices_plot(const CampaignFiles& files, std::size_t response,
                                          bool through_optimum, const ResponseRange& range) {
  const std::string& name = files.responses[response];
  Plot plot;
  plot.name = "surrogate_slices_" + name;
  const char* held = through_optimum ? "the optimum" : "the centre of the design space";
  plot.title = fmt::format("Slices of the surrogate of {} through {}", name, held);
  plot.caption = fmt::format(
      "The surrogate's mean prediction of {} along each factor, the others held at {}, with "
      "the band of ±2σ, σ that of a new simulation there (the model's uncertainty and its "
      "noise).",
      response_label(files, response), held);
  std::string panels;
  std::size_t count = 0;
  const double sr = files.response_unit(response).scale;
  RangeClip clip(range);
  for (std::size_t j = 0; j < files.factors.size(); ++j) {
    const std::string& key = files.factors[j].key;
    const fs::path file = analysis_file(files.directory, fmt::format("slice_{}_{}.csv", name, key));
    if (!fs::exists(file)) continue;
    const csv::CsvFile slice = csv::CsvFile::read(file);
    csv::CsvTable table({key, "mean", "low", "high"});
    for (std::size_t r = 0; r < slice.rows(); ++r) {
      const double mean = slice.number(r, "mean"), sd = slice.number(r, "sd");
      table.add_row({slice.number(r, key) * files.factor_unit(j).scale, clip(mean) * sr,
                     clip(mean - 2 * sd, false) * sr, clip(mean + 2 * sd, false) * sr});
    }
    const std::string data = fmt::format("slice_{}_{}.csv", name, key);
    plot.data.push_back(plot_data(data, table));
    panels += panel_labels(factor_label(files, j), response_label(files, response)) +
              factor_range(files, j, "x") +
              (count == 0 ? "  set key top left opaque box\n" : "  set key off\n") +
              fmt::format(
                  "  plot \"{0}\" using 1:3:4 with filledcurves fc rgb \"#c6dbef\" "
                  "title \"±2σ\", \\\n       \"{0}\" using 1:2 with lines lw 2 lc rgb "
                  "\"#08519c\" title \"mean\"\n",
                  data);
    ++count;
  }
  if (count == 0) return std::nullopt;
  plot.caption += clip.note(name, "the slices", files.response_unit(response));
  lay_out_factor_panels(plot, panels, count);
  return plot;
}

std::optional<Plot> main_effects_plot(const CampaignFiles& files, const csv::CsvFile& effects,
                                      std::size_t response) {
  const std::string& name = files.responses[response];
  const double sr = files.response_unit(response).scale;
  Plot plot;
  plot.name = "main_effects_" + name;
  plot.title = fmt::format("Main effects on {}", name);
  plot.caption = fmt::format(
      "The surrogate's mean of {} along each factor, averaged over all the other factors in the "
      "design space (main_effects.csv): a flat curve is a factor that barely matters on its own; "
      "compare the Sobol' indices.",
      response_label(files, response));
  std::string panels;
  std::size_t count = 0;
  for (std::size_t j = 0; j < files.factors.size(); ++j) {
    const std::string& key = files.factors[j].key;
    csv::CsvTable table({key, "mean"});
    for (std::size_t r = 0; r < effects.rows(); ++r) {
      if (effects.text(r, "response") != name || effects.text(r, "factor") != key) continue;
      table.add_row({effects.number(r, "value") * files.factor_unit(j).scale,
                     effects.number(r, "mean") * sr});
    }
    if (table.rows() == 0) continue;
    const std::string data = fmt::format("main_effect_{}_{}.csv", name, key);
    plot.data.push_back(plot_data(data, table));
    panels += panel_labels(factor_label(files, j), response_label(files, response)) +
              factor_range(files, j, "x") + "  set key off\n" +
              fmt::format("  plot \"{}\" using 1:2 with lines lw 2 lc rgb \"#08519c\"\n", data);
    ++count;
  }
  if (count == 0) return std::nullopt;
  lay_out_factor_panels(plot, panels, count);
  return plot;
}

std::optional<Plot> loo_parity_plot(const CampaignFiles& files, std::size_t response) {
  const std::string& name = files.responses[response];
  const fs::path file = analysis_file(files.directory, fmt::format("loo_{}.csv", name));
  if (!fs::exists(file)) return std::nullopt;
  const csv::CsvFile loo = csv::CsvFile::read(file);
  const double sr = files.response_unit(response).scale;
  csv::CsvTable table({"observed", "predicted", "two_sd"});
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t r = 0; r < loo.rows(); ++r) {
    const double observed = loo.number(r, "observed") * sr,
                 predicted = loo.number(r, "predicted") * sr;
    const double two_sd = 2 * loo.number(r, "sd") * sr;
    low = std::min({low, observed, predicted - two_sd});
    high = std::max({high, observed, predicted + two_sd});
    table.add_row({observed, predicted, two_sd});
  }
  const double margin = 0.05 * (high - low > 0 ? high - low : 1.0);
  Plot plot;
  plot.name = "loo_parity_" + name;
  plot.title = fmt::format("Leave-one-out check of the surrogate of {}", name);
  plot.caption = fmt::format(
      "Each point's {} predicted by the surrogate fitted without it, with ±2σ of the prediction, "
      "against the simulated value; on the dashed line the prediction is exact.",
      response_label(files, response));
  plot.width = 700;
  plot.height = 650;
  plot.data.push_back(plot_data("loo_parity_" + name + ".csv", table));
  plot.commands =
      fmt::format("  set xrange [{0:.9g}:{1:.9g}]\n  set yrange [{0:.9g}:{1:.9g}]\n", low - margin,
                  high + margin) +
      "  set size square\n  set grid\n  set key below\n" +
      panel_labels("simulated " + response_label(files, response),
                   "predicted " + response_label(files, response)) +
      "  plot x with lines dt 2 lc rgb \"#555555\" title \"predicted = simulated\", \\\n"
      "       \"loo_parity_" +
      name +
      ".csv\" using \"observed\":\"predicted\":\"two_sd\" with "
      "yerrorbars pt 7 lc rgb \"#1f77b4\" title \"leave-one-out prediction ±2σ\"\n";
  return plot;
}

std::optional<Plot> sobol_plot(const CampaignFiles& files, const csv::CsvFile& sensitivity,
                               std::size_t response) {
  const std::string& name = files.responses[response];
  csv::CsvTable table(
      {"index", "factor", "first", "first_low", "first_high", "total", "total_low", "total_high"});
  std::string tics;
  long long index = 0;
  for (std::size_t r = 0; r < sensitivity.rows(); ++r) {
    if (sensitivity.text(r, "response") != name) continue;
    const std::string& factor = sensitivity.text(r, "factor");
    table.add_row({index, factor, sensitivity.number(r, "first_order"),
                   sensitivity.number(r, "first_order_low"),
                   sensitivity.number(r, "first_order_high"), sensitivity.number(r, "total"),
                   sensitivity.number(r, "total_low"), sensitivity.number(r, "total_high")});
    tics += fmt::format("{}{} {}", tics.empty() ? "" : ", ", gnuplot_quoted(factor), index);
    ++index;
  }
  if (index == 0) return std::nullopt;
  Plot plot;
  plot.name = "sobol_" + name;
  plot.title = fmt::format("Sobol' indices of {}", name);
  plot.caption = fmt::format(
      "Share of the variance of {} over the design space due to each factor alone (first order) "
      "and with its interactions (total), with their confidence intervals (sensitivity.csv).",
      name);
  plot.width = std::max(600, 200 * static_cast<int>(index) + 200);
  plot.height = 450;
  const std::string data = "sobol_" + name + ".csv";
  plot.data.push_back(plot_data(data, table));
  plot.commands =
      fmt::format("  set xtics ({})\n  set xrange [-0.6:{}]\n", tics, index - 0.4) +
      "  set yrange [0:*]\n  set boxwidth 0.34\n  set style fill solid 0.8 noborder\n"
      "  set grid ytics\n  set key top right\n  set ylabel \"Sobol' index\"\n"
      "  set xlabel \"factor\"\n"
      "  plot \"" +
      data +
      "\" using ($1-0.18):\"first\" with boxes lc rgb \"#6baed6\" title "
      "\"first order\", \\\n"
      "       \"\" using ($1+0.18):\"total\" with boxes lc rgb \"#08519c\" title \"total\", \\\n"
      "       \"\" using ($1-0.18):\"first\":\"first_low\":\"first_high\" with yerrorbars pt -1 "
      "lc rgb \"#333333\" notitle, \\\n"
      "       \"\" using ($1+0.18):\"total\":\"total_low\":\"total_high\" with yerrorbars pt -1 "
      "lc rgb \"#333333\" notitle\n";
  return plot;
}

}  // namespace dmls::reports
