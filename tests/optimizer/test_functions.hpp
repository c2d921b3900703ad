#pragma once
// Analytic test functions with known optima and sensitivity indices, and small helpers shared
// by the optimizer tests.

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>

#include "design/latin_hypercube.hpp"
#include "optimizer/factor_space.hpp"
#include "optimizer/training_data.hpp"

namespace dmls::optimizer::testing {

/// Forrester et al. (2008) on [0, 1]: minimum -6.02074 at x = 0.75725.
inline double forrester(const Eigen::VectorXd& x) {
  const double t = 6.0 * x(0) - 2.0;
  return t * t * std::sin(12.0 * x(0) - 4.0);
}

/// Branin on [-5, 10] x [0, 15]: minimum 0.397887 at (-pi, 12.275), (pi, 2.275), (9.42478, 2.475).
inline double branin(const Eigen::VectorXd& x) {
  constexpr double pi = std::numbers::pi;
  const double b = 5.1 / (4.0 * pi * pi);
  const double c = 5.0 / pi;
  const double t = 1.0 / (8.0 * pi);
  const double u = x(1) - b * x(0) * x(0) + c * x(0) - 6.0;
  return u * u + 10.0 * (1.0 - t) * std::cos(x(0)) + 10.0;
}
constexpr double branin_minimum = 0.397887;

/// Ishigami (a = 7, b = 0.1) on [-pi, pi]^3.
inline double ishigami(const Eigen::VectorXd& x) {
  return std::sin(x(0)) * (1.0 + 0.1 * std::pow(x(2), 4)) + 7.0 * std::pow(std::sin(x(1)), 2);
}

inline FactorSpace forrester_space() {
  return FactorSpace({{"x", {0.0, 1.0, false}}});
}
inline FactorSpace branin_space() {
  return FactorSpace({{"x1", {-5.0, 10.0, false}}, {"x2", {0.0, 15.0, false}}});
}
inline FactorSpace ishigami_space() {
  constexpr double pi = std::numbers::pi;
  return FactorSpace(
      {{"x1", {-pi, pi, false}}, {"x2", {-pi, pi, false}}, {"x3", {-pi, pi, false}}});
}

template <class Function>
Eigen::VectorXd evaluate(Function f, const Eigen::MatrixXd& points) {
  Eigen::VectorXd values(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) values(i) = f(points.row(i).transpose());
  return values;
}

/// A seeded random Latin hypercube of n points, mapped onto the space.
inline Eigen::MatrixXd lhs_points(const FactorSpace& space, int n, std::uint64_t seed) {
  return space.cube().from_cube(
      design::random_latin_hypercube(n, static_cast<int>(space.dimension()), seed));
}

/// f sampled at a seeded Latin hypercube of n points.
template <class Function>
TrainingData lhs_data(Function f, const FactorSpace& space, int n, std::uint64_t seed) {
  const Eigen::MatrixXd x = lhs_points(space, n, seed);
  return TrainingData(space, x, evaluate(f, x));
}

/// f at each point plus independent N(0, sigma²) noise, `runs` times: row i holds point i's runs.
/// Seeded (GSL's Mersenne twister), so every test sees the same noise.
template <class Function>
Eigen::MatrixXd noisy_runs(Function f, const Eigen::MatrixXd& points, int runs, double sigma,
                           unsigned long seed) {
  const std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                         gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  Eigen::MatrixXd values(points.rows(), runs);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const double truth = f(points.row(i).transpose());
    for (int r = 0; r < runs; ++r) values(i, r) = truth + gsl_ran_gaussian(rng.get(), sigma);
  }
  return values;
}

/// A replicated campaign's data: each point's mean of `runs` noisy runs, with the variance of
/// that mean (sample variance / runs) and the run count.
template <class Function>
TrainingData replicated_data(Function f, const FactorSpace& space, const Eigen::MatrixXd& points,
                             int runs, double sigma, unsigned long seed) {
  const Eigen::MatrixXd values = noisy_runs(f, points, runs, sigma, seed);
  const Eigen::VectorXd means = values.rowwise().mean();
  const Eigen::VectorXd sample_variance =
      (values.colwise() - means).rowwise().squaredNorm() / static_cast<double>(runs - 1);
  return TrainingData(space, points, means, sample_variance / static_cast<double>(runs),
                      Eigen::VectorXd::Constant(points.rows(), runs));
}

/// A regular grid of m points per axis over a 1- or 2-D space.
inline Eigen::MatrixXd grid(const FactorSpace& space, Eigen::Index m) {
  const Eigen::Index d = space.dimension();
  const Eigen::Index count = d == 1 ? m : m * m;
  Eigen::MatrixXd cube(count, d);
  for (Eigen::Index k = 0; k < count; ++k) {
    cube(k, 0) = static_cast<double>(k % m) / static_cast<double>(m - 1);
    if (d == 2) cube(k, 1) = static_cast<double>(k / m) / static_cast<double>(m - 1);
  }
  return space.cube().from_cube(cube);
}

}  // namespace dmls::optimizer::testing
