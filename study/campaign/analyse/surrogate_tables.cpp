#include "campaign/analyse/surrogate_tables.hpp"

#include <algorithm>
#include <numeric>

namespace dmls::campaign {

namespace {

// Fine enough that contour lines and the ±2σ band look smooth, small enough that a kriging model
// predicts them in well under a second.
constexpr Eigen::Index kGridSteps = 41;
constexpr Eigen::Index kSliceSteps = 101;

double even_step(Eigen::Index step, Eigen::Index steps) {
  return static_cast<double>(step) / static_cast<double>(steps - 1);
}

/// Points at `held` except on the unit-cube axes `axes`, which take the columns of `cube_values`
/// (one point per row); in factor units.
Eigen::MatrixXd points_along(const optimizer::UnitCube& cube, const Eigen::VectorXd& held,
                             const std::vector<Eigen::Index>& axes,
                             const Eigen::MatrixXd& cube_values) {
  Eigen::MatrixXd u = cube.to_cube(held.transpose()).replicate(cube_values.rows(), 1);
  for (std::size_t a = 0; a < axes.size(); ++a) {
    u.col(axes[a]) = cube_values.col(static_cast<Eigen::Index>(a));
  }
  return cube.from_cube(u);
}

/// The columns of `axes`, then mean and sd, one row per point, then the constraints' margin
/// when there are constraints.
csv::CsvTable prediction_table(const optimizer::Surrogate& model, const Eigen::MatrixXd& x,
                               const std::vector<Eigen::Index>& axes,
                               const std::vector<optimizer::Constraint>& constraints = {}) {
  const optimizer::FactorSpace& space = model.data().space();
  std::vector<std::string> header;
  for (const Eigen::Index j : axes) header.push_back(space.factor(j).name);
  header.insert(header.end(), {"mean", "sd"});
  if (!constraints.empty()) header.emplace_back("margin");
  csv::CsvTable table(header);
  const optimizer::Prediction p = model.predict(x);
  const Eigen::VectorXd sd = simulation_sd(p);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    std::vector<csv::CsvCell> row;
    for (const Eigen::Index j : axes) row.emplace_back(x(i, j));
    row.insert(row.end(), {p.mean(i), sd(i)});
    if (!constraints.empty()) {
      row.emplace_back(optimizer::constraint_margin(constraints, x.row(i).transpose()));
    }
    table.add_row(std::move(row));
  }
  return table;
}

csv::CsvTable loo_table(const optimizer::Surrogate& model) {
  const optimizer::Validation& loo = model.leave_one_out();
  csv::CsvTable table({"observed", "predicted", "sd"});
  for (Eigen::Index i = 0; i < loo.prediction.size(); ++i) {
    table.add_row({model.data().y()(i), loo.prediction(i), loo.sd(i)});
  }
  return table;
}

/// The even steps and the held point itself: a kriging model can dip sharply between two steps
/// at a data point, and the curve must pass through the optimum the plot marks.
csv::CsvTable slice_table(const optimizer::Surrogate& model, const Eigen::VectorXd& held,
                          Eigen::Index factor) {
  const auto& cube = model.data().space().cube();
  std::vector<double> along{cube.to_cube(held.transpose())(factor)};
  for (Eigen::Index i = 0; i < kSliceSteps; ++i) along.push_back(even_step(i, kSliceSteps));
  std::sort(along.begin(), along.end());
  along.erase(std::unique(along.begin(), along.end()), along.end());
  const Eigen::MatrixXd steps =
      Eigen::Map<const Eigen::VectorXd>(along.data(), static_cast<Eigen::Index>(along.size()));
  return prediction_table(model, points_along(cube, held, {factor}, steps), {factor});
}

/// Factor `axes[0]` in the outer loop, `axes[1]` in the inner, as docs/reports.md says; the
/// constraints' margin last when there are constraints.
csv::CsvTable grid_table(const optimizer::Surrogate& model, const Eigen::VectorXd& held,
                         const std::vector<Eigen::Index>& axes,
                         const std::vector<optimizer::Constraint>& constraints) {
  Eigen::MatrixXd steps(kGridSteps * kGridSteps, 2);
  for (Eigen::Index a = 0; a < kGridSteps; ++a) {
    for (Eigen::Index b = 0; b < kGridSteps; ++b) {
      steps.row(a * kGridSteps + b) << even_step(a, kGridSteps), even_step(b, kGridSteps);
    }
  }
  const auto& cube = model.data().space().cube();
  return prediction_table(model, points_along(cube, held, axes, steps), axes, constraints);
}

/// The two factors to map, in factor order: those of largest total index, else the first two.
std::vector<Eigen::Index> mapped_factors(const std::vector<double>* totals, Eigen::Index factors) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(factors));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  if (totals != nullptr) {
    std::stable_sort(order.begin(), order.end(), [totals](Eigen::Index a, Eigen::Index b) {
      return (*totals)[static_cast<std::size_t>(a)] > (*totals)[static_cast<std::size_t>(b)];
    });
  }
  std::vector<Eigen::Index> two(order.begin(), order.begin() + 2);
  std::sort(two.begin(), two.end());
  return two;
}

}  // namespace

Eigen::VectorXd design_centre(const optimizer::FactorSpace& space) {
  return space.cube().from_cube(Eigen::RowVectorXd::Constant(space.dimension(), 0.5)).transpose();
}

std::vector<SurrogateTable> surrogate_tables(
    const ResponseFits& fits, const std::map<std::string, std::vector<double>>& total_indices,
    const Eigen::VectorXd& held, const std::vector<optimizer::Constraint>& constraints) {
  std::vector<SurrogateTable> tables;
  for (const ResponseModel& m : fits.models) {
    const optimizer::Surrogate& model = *m.model;
    const optimizer::FactorSpace& space = model.data().space();
    tables.push_back({"loo_" + m.response + ".csv", loo_table(model)});
    for (Eigen::Index j = 0; j < space.dimension(); ++j) {
      tables.push_back({"slice_" + m.response + "_" + space.factor(j).name + ".csv",
                        slice_table(model, held, j)});
    }
    if (space.dimension() < 2) continue;
    const auto totals = total_indices.find(m.response);
    const std::vector<Eigen::Index> axes = mapped_factors(
        totals == total_indices.end() ? nullptr : &totals->second, space.dimension());
    tables.push_back(
        {"surrogate_grid_" + m.response + ".csv", grid_table(model, held, axes, constraints)});
  }
  return tables;
}

}  // namespace dmls::campaign
