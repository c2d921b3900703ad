// Tests of the points refinement must avoid (study/campaign/analyse/refinement.hpp): every finished
// point without a value of the objective, whatever its kind, and no other.

#include <gtest/gtest.h>

#include <limits>
#include <map>

#include "campaign/analyse/refinement.hpp"

namespace {

using namespace dmls::campaign;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PointRecord record(int id, bool ok, double objective) {
  PointRecord r;
  r.id = id;
  r.ok = ok;
  r.responses = {1.0, objective};
  return r;
}

TEST(Refinement, FailedPointsAreThoseWithoutAValueOfTheObjective) {
  Plan plan;
  plan.values = (Eigen::MatrixXd(6, 1) << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6).finished();
  plan.origins = {{PointKind::design, 0},     {PointKind::design, 0},       {PointKind::design, 0},
                  {PointKind::refinement, 1}, {PointKind::verification, 0}, {PointKind::design, 0}};
  // Point 6 has not finished: it has no record, so it is pending, not failed.
  const Records records = {{{1, 1}, record(1, true, 2.0)},
                           {{2, 1}, record(2, false, kNaN)},
                           {{3, 1}, record(3, true, kNaN)},
                           {{4, 1}, record(4, false, kNaN)},
                           {{5, 1}, record(5, false, kNaN)}};
  const Eigen::MatrixXd failed = failed_points(plan, records, 1);
  EXPECT_EQ(failed, (Eigen::MatrixXd(4, 1) << 0.2, 0.3, 0.4, 0.5).finished());
  // Point 3 did give the other response: it is not failed for that one.
  EXPECT_EQ(failed_points(plan, records, 0), (Eigen::MatrixXd(3, 1) << 0.2, 0.4, 0.5).finished());
}

TEST(Refinement, APointWithOneReplicateThatGaveAValueIsNotFailed) {
  Plan plan;
  plan.values = (Eigen::MatrixXd(2, 1) << 0.1, 0.2).finished();
  plan.origins = {{PointKind::design, 0}, {PointKind::design, 0}};
  PointRecord second = record(1, true, 3.0);
  second.replicate = 2;
  const Records records = {{{1, 1}, record(1, false, kNaN)},
                           {{1, 2}, second},
                           {{2, 1}, record(2, false, kNaN)},
                           {{2, 2}, record(2, true, kNaN)}};
  EXPECT_EQ(failed_points(plan, records, 1), (Eigen::MatrixXd(1, 1) << 0.2).finished());
}

}  // namespace
