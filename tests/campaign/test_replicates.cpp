// Tests of the replicates' seeds and scan placement (study/campaign/plan/replicates.hpp) and of the
// statistics of a point's replicates (study/campaign/store/point_means.hpp), against hand-computed
// values and the defining properties.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "campaign/plan/replicates.hpp"
#include "campaign/plan/study_schema.hpp"
#include "campaign/store/point_means.hpp"
#include "config/loader.hpp"

namespace {

using namespace dmls::campaign;

TEST(Replicates, TheFirstReplicateKeepsTheCampaignSeedAndTheOthersDiffer) {
  EXPECT_EQ(replicate_seed(7, 1), 7u);
  std::set<std::uint64_t> seeds{7};
  for (int r = 2; r <= 50; ++r) {
    const std::uint64_t seed = replicate_seed(7, r);
    EXPECT_LT(seed, std::uint64_t{1} << 52) << "a double must hold it exactly (Config::set)";
    EXPECT_TRUE(seeds.insert(seed).second) << "replicate " << r << " repeats a seed";
  }
  EXPECT_NE(replicate_seed(8, 2), replicate_seed(7, 2));
}

TEST(Replicates, PlacementFractionsAreUniformWithinHalfAHatch) {
  double sum_x = 0.0, sum_y = 0.0;
  constexpr int kDraws = 2000;
  for (int r = 1; r <= kDraws; ++r) {
    const auto [fx, fy] = placement_fractions(11, r);
    ASSERT_GE(fx, -0.5);
    ASSERT_LT(fx, 0.5);
    ASSERT_GE(fy, -0.5);
    ASSERT_LT(fy, 0.5);
    sum_x += fx;
    sum_y += fy;
  }
  // The mean of 2000 uniform draws on [-1/2, 1/2) has sd 0.29 / sqrt(2000) = 0.0065.
  EXPECT_NEAR(sum_x / kDraws, 0.0, 0.03);
  EXPECT_NEAR(sum_y / kDraws, 0.0, 0.03);
  EXPECT_EQ(placement_fractions(11, 3), placement_fractions(11, 3));
  EXPECT_NE(placement_fractions(11, 3), placement_fractions(11, 4));
}

TEST(Replicates, AReplicateSetsItsSeedAndAShiftWithinTheMargin) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "dmls_replicates_shift.toml";
  std::ofstream(file) << "[campaign]\nseed = 5\nreplicates = 3\n[laser]\nhatch = \"0.3 mm\"\n"
                         "margin = \"0.1 mm\"\n[[design.factor]]\nkey = \"laser.power\"\n"
                         "min = \"100 W\"\nmax = \"200 W\"\n";
  const dmls::config::Config campaign =
      dmls::config::load_input(file, dmls::campaign::study_schema());
  const ReplicateSettings settings = read_replicates(campaign);
  EXPECT_EQ(settings.count, 3);
  EXPECT_TRUE(settings.random_placement) << "auto is random with replicates";
  for (int r = 1; r <= 3; ++r) {
    dmls::config::Config point = campaign;
    apply_replicate(point, settings, r);
    EXPECT_EQ(static_cast<std::uint64_t>(point.integer("campaign.seed")), replicate_seed(5, r));
    const auto [fx, fy] = placement_fractions(5, r);
    // The hatch (0.3 mm) exceeds twice the margin (0.2 mm): the shift is limited to the margin.
    EXPECT_DOUBLE_EQ(point.real("laser.shift_x"), fx * 0.2e-3);
    EXPECT_DOUBLE_EQ(point.real("laser.shift_y"), fy * 0.2e-3);
    EXPECT_LE(std::abs(point.real("laser.shift_x")), 0.1e-3);
  }
  std::filesystem::remove(file);
}

TEST(PointMeans, SpreadIsTheSampleMeanSdAndStandardError) {
  const ReplicateSpread s = spread_of({1.0, 2.0, 3.0, 6.0, NAN});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(14.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.se, std::sqrt(14.0 / 3.0) / 2.0);
  // t(0.975, 3) = 3.182446 (tables).
  EXPECT_NEAR(half_width_95(s), 3.182446 * s.se, 1e-5);
  EXPECT_TRUE(std::isnan(spread_of({4.0}).sd));
  EXPECT_TRUE(std::isnan(half_width_95(spread_of({4.0}))));
}

TEST(PointMeans, NoiseOfMeansIsModeratedTowardsARobustCommonVariance) {
  EXPECT_FALSE(noise_of_means({spread_of({1.0}), spread_of({2.0})}))
      << "without replicates the noise is unknown";
  // Two points of 3 values with s² = 1 (d = 2): log s0² = log 1 - ψ(1) + log 1 = γ (Euler's
  // constant), since E[log s²] lies γ below log σ² for d = 2.
  const ReplicateSpread a = spread_of({0.0, 1.0, 2.0});
  const ReplicateSpread b = spread_of({5.0, 6.0, 7.0});
  const ReplicateSpread single = spread_of({3.0});
  constexpr double kEuler = 0.57721566490153286;
  EXPECT_NEAR(prior_variance({a, b}), std::exp(kEuler), 1e-12);
  const Eigen::VectorXd noise = *noise_of_means({a, b, single});
  const double moderated = (2.0 * 1.0 + kPriorDegrees * std::exp(kEuler)) / (2.0 + kPriorDegrees);
  EXPECT_NEAR(noise(0), moderated / 3.0, 1e-12);
  EXPECT_NEAR(noise(1), moderated / 3.0, 1e-12);
  EXPECT_NEAR(noise(2), std::exp(kEuler), 1e-12) << "one value: the prior over 1";
}

TEST(PointMeans, OneWildPointDoesNotSetEveryPointsNoise) {
  std::vector<ReplicateSpread> spreads;
  for (int i = 0; i < 5; ++i) spreads.push_back(spread_of({-1.0, 0.0, 1.0}));  // s² = 1
  spreads.push_back(spread_of({-100.0, 0.0, 100.0}));                          // s² = 10⁴
  const double pooled = (5 * 2 * 1.0 + 2 * 1e4) / 12.0;  // 1667: what a mean of s² gives
  const double prior = prior_variance(spreads);
  EXPECT_LT(prior, 15.0) << "pooled mean of s² " << pooled;
  const Eigen::VectorXd noise = *noise_of_means(spreads);
  EXPECT_LT(noise(0), 3.0) << "a quiet point keeps a small noise";
  EXPECT_GT(noise(5), 1000.0) << "the wild point keeps most of its own variance";
}

}  // namespace
