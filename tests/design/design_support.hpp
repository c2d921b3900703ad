#pragma once
// Checks shared by the design tests, written independently of the code under test.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace dmls::design::testing_support {

/// Every column has exactly one point in each of the n strata [s/n, (s+1)/n).
inline ::testing::AssertionResult is_latin_hypercube(const Eigen::MatrixXd& points) {
  const Eigen::Index n = points.rows();
  for (Eigen::Index column = 0; column < points.cols(); ++column) {
    std::vector<int> count(static_cast<std::size_t>(n), 0);
    for (Eigen::Index row = 0; row < n; ++row) {
      const double x = points(row, column);
      if (!(x >= 0.0 && x < 1.0)) {
        return ::testing::AssertionFailure() << "x(" << row << ", " << column << ") = " << x;
      }
      ++count[static_cast<std::size_t>(std::floor(x * static_cast<double>(n)))];
    }
    const auto bad = std::find_if(count.begin(), count.end(), [](int c) { return c != 1; });
    if (bad != count.end()) {
      return ::testing::AssertionFailure()
             << "column " << column << ": stratum " << (bad - count.begin()) << " holds " << *bad
             << " points";
    }
  }
  return ::testing::AssertionSuccess();
}

/// Column `column` sorted: two designs with the same sorted columns differ only by permutations.
inline std::vector<double> sorted_column(const Eigen::MatrixXd& points, Eigen::Index column) {
  std::vector<double> values(points.col(column).begin(), points.col(column).end());
  std::sort(values.begin(), values.end());
  return values;
}

}  // namespace dmls::design::testing_support
