// Tests of the answer for people (reports/answer.hpp): an optimum.json like the quickstart's gives
// the settings, the prediction, the verification and the limits in the factors' input units, and
// each warning that limits the trust in it.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "reports/answer.hpp"

namespace {

using dmls::reports::Answer;
using dmls::reports::compose_answer;
using nlohmann::json;

/// An optimum.json as a quickstart run writes it (SI values, rounded here).
json quickstart_optimum() {
  return json::parse(R"json({
 "point": {"laser.hatch": 0.0001362, "laser.power": 190.4, "laser.speed": 0.9173},
 "units": {"laser.hatch": "m", "laser.power": "W", "laser.speed": "m/s"},
 "objective": 0.1631, "feasible": true,
 "objective_response": {"name": "sintering_window_fraction", "sense": "maximize", "unit": "1"},
 "variables": [{"name": "laser.power", "value": 190.4, "bound": "interior"},
               {"name": "laser.speed", "value": 0.9173, "bound": "interior"},
               {"name": "laser.hatch", "value": 0.0001362, "bound": "interior"}],
 "constraints": [{"name": "build_rate >= limit", "value": 8.0e-5, "relation": "at_least",
                  "limit": 8.0e-5, "satisfied": true, "active": true,
                  "response": "build_rate", "unit": "m^2/s"}],
 "on_bound": [], "active_constraints": ["build_rate >= limit"],
 "predicted": {"sintering_window_fraction": {"mean": 0.1631, "sd": 0.0204, "unit": "1"}},
 "objective_model": {"model": "kriging (matern52, constant trend)", "points": 20,
                     "loo_q2": 0.927, "loo_rmse": 0.012, "replicates": 3,
                     "noise": {
  "noise_sd" : 0.0201, "signal_sd" : 0.0493, "distinguishable" : true, "anova_p" : 6e-18}},
 "interval": {"level": 0.95, "variables": {
   "laser.hatch": {"low": 0.0001343, "high": 0.0001391, "median": 0.000136, "unit": "m"},
   "laser.power": {"low": 177.5, "high": 199.6, "median": 190, "unit": "W"},
   "laser.speed": {"low": 0.8008, "high": 1.0, "median": 0.9, "unit": "m/s"}}},
 "verification": {
  "id" : 24, "status" : "done",
                        "replicates" : 3,
                        "comparison" : {
                          "sintering_window_fraction" : {
                            "predicted" : 0.1631,
                            "sd" : 0.0131,
                            "simulated" : 0.1802,
                            "simulated_n" : 3,
                            "simulated_sd" : 0.023,
                            "simulated_interval_95" : 0.0572,
                            "difference" : 0.0171,
                            "standardised" : 1.305
                          }
                        },
                                       "constraints" : [ {
                                         "response" : "build_rate",
                                         "simulated" : 8.0e-5,
                                         "min" : 8.0e-5,
                                         "max" : null,
                                         "satisfied" : true
                                       } ]
}
})json");
}

std::string statement(const Answer& answer, const std::string& label) {
  for (const auto& s : answer.statements) {
    if (s.label == label) return s.text;
  }
  ADD_FAILURE() << "no statement " << label;
  return "";
}

TEST(Answer, StatesTheSettingsPredictionVerificationAndLimitsInInputUnits) {
  const Answer answer = compose_answer(quickstart_optimum());
  ASSERT_FALSE(answer.statements.empty());
  EXPECT_EQ(answer.statements.front().label, "recommended settings");
  EXPECT_EQ(statement(answer, "recommended settings"),
            "laser.power = 190 W (95 % interval 178 to 200 W), laser.speed = 917 mm/s (95 % "
            "interval 801 to 1000 mm/s), laser.hatch = 0.136 mm (95 % interval 0.134 to 0.139 mm)");
  EXPECT_EQ(statement(answer, "predicted sintering_window_fraction"),
            "0.163 (the surrogate's maximum; 95 % interval of one run 0.123 to 0.203)");
  EXPECT_EQ(statement(answer, "verification"),
            "point 24, mean of 3 replicate beds 0.18 ± 0.0572 (95 %); 1.3 sd above the "
            "prediction 0.163 ± 0.0131 (sd of a mean of 3 runs)");
  EXPECT_EQ(statement(answer, "limits"),
            "build_rate at least 80 mm²/s (active: 80 mm²/s predicted)");
  EXPECT_EQ(statement(answer, "surrogate of sintering_window_fraction"),
            "kriging (matern52, constant trend) from 20 points, leave-one-out Q² 0.927");
  EXPECT_NE(statement(answer, "noise").find("sd 0.0201 per run (from 3 replicate beds per point)"),
            std::string::npos);
  EXPECT_TRUE(answer.warnings.empty());
  EXPECT_EQ(answer.lines().back(), "warnings: none");
}

TEST(Answer, ItsJsonCarriesEachSettingWithItsUnitAndInterval) {
  const json out = compose_answer(quickstart_optimum()).to_json();
  ASSERT_EQ(out["settings"].size(), 3u);
  EXPECT_EQ(out["settings"][2]["factor"], "laser.hatch");
  EXPECT_EQ(out["settings"][2]["unit"], "mm");
  EXPECT_NEAR(out["settings"][2]["value"].get<double>(), 0.1362, 1e-12);
  EXPECT_NEAR(out["settings"][1]["interval"][0].get<double>(), 800.8, 1e-9);
  EXPECT_EQ(out["settings"][1]["position"], "interior");
  EXPECT_EQ(out["statements"][0]["label"], "recommended settings");
  EXPECT_TRUE(out["warnings"].empty());
}

TEST(Answer, WarnsOfABoundAPoorFitNoiseAMisfitAndABetterPoint) {
  json optimum = quickstart_optimum();
  optimum["variables"][1]["bound"] = "upper";
  optimum["objective_model"]["loo_q2"] = 0.31;
  optimum["objective_model"]["noise"]["distinguishable"] = false;
  optimum["verification"]["comparison"]["sintering_window_fraction"]["standardised"] = -2.6;
  optimum["verification"]["constraints"][0]["satisfied"] = false;
  optimum["verification"]["constraints"][0]["simulated"] = 7.5e-5;
  optimum["better_point_run"] = json::parse(
      R"({"id": 12, "point": {"laser.hatch": 0.00014, "laser.power": 200, "laser.speed": 0.9},
          "mean": 0.19, "n": 3, "verification_mean": 0.18, "p_value": 0.03,
          "significant": true})");
  const Answer answer = compose_answer(optimum);
  const std::string all = [&] {
    std::string text;
    for (const std::string& w : answer.warnings) text += w + "\n";
    return text;
  }();
  for (const std::string expected :
       {"laser.speed is at the upper bound of the design", "leave-one-out Q² 0.31, below 0.5",
        "not distinguishable from the noise", "the verification lies 2.6 sd from the prediction",
        "build_rate, 75 mm²/s, misses its limit (at least 80 mm²/s)",
        "point 12 already run (laser.hatch = 0.14 mm, laser.power = 200 W, laser.speed = 900 "
        "mm/s) is better",
        "one-sided p = 0.03: significant"}) {
    EXPECT_NE(all.find(expected), std::string::npos) << expected << " not in\n" << all;
  }
  EXPECT_NE(statement(answer, "limits")
                .find("laser.speed at the upper bound of the design (917 "
                      "mm/s)"),
            std::string::npos);
  EXPECT_NE(statement(answer, "verification").find("2.6 sd below"), std::string::npos);

  // Within the noise, the run is shown beside the answer and is no warning.
  optimum["better_point_run"]["p_value"] = 0.47;
  optimum["better_point_run"]["significant"] = false;
  const Answer as_good = compose_answer(optimum);
  for (const std::string& w : as_good.warnings) {
    EXPECT_EQ(w.find("already run"), std::string::npos) << w;
  }
  EXPECT_NE(statement(as_good, "already run").find("one-sided p = 0.47: within the noise"),
            std::string::npos);
}

TEST(Answer, WarnsWhenTheRecommendedSettingsBoilTheBed) {
  json optimum = quickstart_optimum();
  const auto boiling_warnings = [](const Answer& answer) {
    std::vector<std::string> found;
    for (const std::string& w : answer.warnings) {
      if (w.find("boiling point") != std::string::npos) found.push_back(w);
    }
    return found;
  };
  EXPECT_TRUE(boiling_warnings(compose_answer(optimum)).empty()) << "no fraction recorded";
  optimum["verification"]["boiled_fraction"] = 0.0;
  EXPECT_TRUE(boiling_warnings(compose_answer(optimum)).empty()) << "nothing boiled";
  optimum["verification"]["boiled_fraction"] = 0.152;
  const std::vector<std::string> warned = boiling_warnings(compose_answer(optimum));
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_NE(warned[0].find("15 % of the scanned region's particles exceeded the boiling point on "
                           "the verification beds (mean of 3)"),
            std::string::npos)
      << warned[0];
  EXPECT_NE(warned[0].find("optimize.constraint"), std::string::npos) << "what to do";
}

TEST(Answer, WithoutReplicatesOrVerificationItSaysWhatIsUnchecked) {
  json optimum = quickstart_optimum();
  optimum.erase("verification");
  optimum["objective_model"]["replicates"] = 1;
  const Answer answer = compose_answer(optimum);
  EXPECT_EQ(statement(answer, "verification"), "not run (optimize.verify = false)");
  ASSERT_EQ(answer.warnings.size(), 2u);
  EXPECT_EQ(answer.warnings[0], "the prediction was not checked by a simulation");
  EXPECT_NE(answer.warnings[1].find("bed-to-bed noise is not measured"), std::string::npos);
}

}  // namespace

namespace {

/// The quickstart's optimum with its trade-off against build rate: a front from 130 to
/// 160 mm^2/s whose second point predicts the optimum's objective within one run's sd.
json with_trade_off(double second_objective) {
  json optimum = quickstart_optimum();
  const auto point = [](double power, double speed, double hatch) {
    return json{{"laser.power", power}, {"laser.speed", speed}, {"laser.hatch", hatch}};
  };
  optimum["trade_off"] = {
      {"response", "build_rate"},
      {"unit", "m^2/s"},
      {"sense", "maximize"},
      {"at_optimum", 1.249e-4},
      {"levels", 3},
      {"file", "pareto.csv"},
      {"front",
       {{{"objective", 0.1625}, {"trade_off", 1.30e-4}, {"point", point(190.4, 0.955, 1.361e-4)}},
        {{"objective", second_objective},
         {"trade_off", 1.41e-4},
         {"point", point(196.8, 1.0, 1.412e-4)}},
        {{"objective", 0.0568}, {"trade_off", 1.60e-4}, {"point", point(143.1, 1.0, 1.6e-4)}}}}};
  return optimum;
}

TEST(Answer, StatesTheTradeOffAndAFasterSettingWithinTheNoise) {
  const Answer answer = compose_answer(with_trade_off(0.153));
  EXPECT_EQ(statement(answer, "trade-off"),
            "along the front of 3 points (tables/pareto.csv), build_rate from 130 mm²/s to "
            "160 mm²/s goes with sintering_window_fraction from 0.163 to 0.0568; the recommended "
            "settings give build_rate 125 mm²/s");
  // 0.153 lies within the sd of one run (0.0204) of the optimum's 0.1631; 0.0568 does not.
  EXPECT_EQ(statement(answer, "as good within the noise"),
            "laser.power = 197 W, laser.speed = 1000 mm/s, laser.hatch = 0.141 mm gives "
            "build_rate 141 mm²/s (recommended: 125 mm²/s) at a predicted "
            "sintering_window_fraction of 0.153, within the sd of one run (0.0204) of the "
            "optimum's");
}

// A fraction predicted above 1 is the surrogate's extrapolation: the answer shows the prediction
// and says it lies past what the response can take (optimum.json's objective range), rather than
// clipping it; a record without the range (written before 2026-12-24) gets no note.
TEST(Answer, SaysWhenAPredictionLiesPastWhatTheResponseCanTake) {
  json optimum = with_trade_off(0.153);
  optimum["trade_off"]["front"][0]["objective"] = 1.04;
  EXPECT_EQ(statement(compose_answer(optimum), "trade-off").find("past"), std::string::npos);
  optimum["objective_response"]["range"] = {0.0, 1.0};
  EXPECT_NE(statement(compose_answer(optimum), "trade-off")
                .find("from 1.04 (past the largest value it can take, 1) to 0.0568;"),
            std::string::npos);
  EXPECT_EQ(statement(compose_answer(optimum), "predicted sintering_window_fraction").find("past"),
            std::string::npos);
  optimum["predicted"]["sintering_window_fraction"]["mean"] = -0.02;
  EXPECT_NE(statement(compose_answer(optimum), "predicted sintering_window_fraction")
                .find("-0.02 (past the smallest value it can take, 0)"),
            std::string::npos);
}

TEST(Answer, OffersNoAlternativeBeyondTheNoise) {
  // The second point now costs more than one run's sd; the first is within it, but its build
  // rate (130 against 125 mm^2/s) is still better by more than a percent: it is offered.
  const Answer answer = compose_answer(with_trade_off(0.12));
  EXPECT_NE(statement(answer, "as good within the noise").find("build_rate 130 mm²/s"),
            std::string::npos);
  // Without a front point as good, nothing is offered.
  json optimum = with_trade_off(0.12);
  optimum["trade_off"]["front"][0]["objective"] = 0.13;
  for (const auto& s : compose_answer(optimum).statements) {
    EXPECT_NE(s.label, "as good within the noise") << s.text;
  }
}

}  // namespace
