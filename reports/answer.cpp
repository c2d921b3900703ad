#include "answer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "reports/analysis_files.hpp"
#include "reports/display_units.hpp"

namespace dmls::reports {

namespace {

using nlohmann::json;

/// Three significant digits: what a machine's settings and a response's scatter can use.
constexpr int kDigits = 3;
/// A trade-off this much (relative) better than the optimum's is worth an alternative setting.
constexpr double kClearlyBetterTradeOff = 0.01;
/// The normal quantile of a two-sided 95 % interval.
constexpr double kZ95 = 1.959964;

double number(const json& value) {
  return value.is_null() ? NAN : value.get<double>();
}

std::string shown(double value_si, const std::string& si_unit) {
  return quantity(value_si, si_unit, kDigits);
}

/// "178 to 200 W" ("to", not a dash: either end may be negative).
std::string range(double low_si, double high_si, const std::string& si_unit) {
  const DisplayUnit unit = display_unit(si_unit);
  return rounded(low_si * unit.scale, kDigits) + " to " + shown(high_si, si_unit);
}

/// The SI unit of a response optimum.json names: a constraint's, else a prediction's.
std::string response_unit(const json& optimum, const std::string& response) {
  for (const json& c : optimum.at("constraints")) {
    if (c.value("response", std::string()) == response) return c.value("unit", std::string());
  }
  const json predicted = optimum.value("predicted", json::object());
  return predicted.contains(response) ? predicted.at(response).value("unit", std::string()) : "";
}

std::vector<AnswerSetting> settings_of(const json& optimum) {
  const json units = optimum.value("units", json::object());
  const json intervals =
      optimum.contains("interval") ? optimum.at("interval").at("variables") : json::object();
  std::vector<AnswerSetting> settings;
  const auto setting = [&](const std::string& factor, double value_si, const std::string& where) {
    const DisplayUnit unit = display_unit(units.value(factor, std::string()));
    AnswerSetting s{factor, value_si * unit.scale, unit.unit, {}, {}, where};
    if (intervals.contains(factor)) {
      const double low = number(intervals.at(factor).at("low"));
      const double high = number(intervals.at(factor).at("high"));
      if (std::isfinite(low) && std::isfinite(high)) {
        s.low = low * unit.scale;
        s.high = high * unit.scale;
      }
    }
    settings.push_back(s);
  };
  // The varied factors in the order of the optimisation, then those it held fixed.
  for (const json& v : optimum.at("variables")) setting(v.at("name"), v.at("value"), v.at("bound"));
  for (const auto& [factor, value] : optimum.at("point").items()) {
    const bool varied = std::any_of(optimum.at("variables").begin(), optimum.at("variables").end(),
                                    [&f = factor](const json& v) { return v.at("name") == f; });
    if (!varied) setting(factor, value, "fixed");
  }
  return settings;
}

std::string settings_text(const std::vector<AnswerSetting>& settings, double level) {
  std::string text;
  for (const AnswerSetting& s : settings) {
    const std::string unit = s.unit.empty() ? "" : " " + s.unit;
    text += fmt::format("{}{} = {}{}", text.empty() ? "" : ", ", s.factor,
                        rounded(s.value, kDigits), unit);
    if (s.low) {
      text += fmt::format(" ({:.0f} % interval {} to {}{})", 100 * level, rounded(*s.low, kDigits),
                          rounded(*s.high, kDigits), unit);
    }
    if (s.position == "fixed") text += " (fixed)";
  }
  return text;
}

/// The constraints at the optimum and the factors on a bound of the design.
std::string limits_text(const json& optimum, const std::vector<AnswerSetting>& settings) {
  std::string text;
  for (const json& c : optimum.at("constraints")) {
    const std::string unit = c.value("unit", std::string());
    const std::string state = c.at("active").get<bool>()       ? "active"
                              : !c.at("satisfied").get<bool>() ? "violated"
                                                               : "met";
    text += fmt::format("{}{} {} {} ({}: {} predicted)", text.empty() ? "" : "; ",
                        c.value("response", c.at("name").get<std::string>()),
                        relation_words(c.at("relation")), shown(c.at("limit"), unit), state,
                        shown(c.at("value"), unit));
  }
  for (const AnswerSetting& s : settings) {
    if (s.position != "lower" && s.position != "upper") continue;
    text +=
        fmt::format("{}{} at the {} bound of the design ({}{})", text.empty() ? "" : "; ", s.factor,
                    s.position, rounded(s.value, kDigits), s.unit.empty() ? "" : " " + s.unit);
  }
  return text.empty() ? "none: the optimum lies inside the design space and on no constraint"
                      : text;
}

void add_verification(const json& optimum, const std::string& objective, Answer& answer) {
  if (!optimum.contains("verification")) {
    answer.statements.push_back({"verification", "not run (optimize.verify = false)"});
    answer.warnings.push_back("the prediction was not checked by a simulation");
    return;
  }
  const json& v = optimum.at("verification");
  const int id = v.at("id");
  const std::string status = v.at("status");
  if (status != "done") {
    const std::string what =
        status == "failed" ? fmt::format("point {} failed: {}", id, v.value("error", std::string()))
                           : fmt::format("point {} has not run yet", id);
    answer.statements.push_back({"verification", what});
    answer.warnings.push_back("the prediction was not checked by a simulation: " + what);
    return;
  }
  const std::string unit = response_unit(optimum, objective);
  const json& c = v.at("comparison").at(objective);
  const int n = c.at("simulated_n");
  const double standardised = number(c.at("standardised"));
  const std::string simulated =
      n >= 2 ? fmt::format("mean of {} replicate beds {} ± {} (95 %)", n,
                           shown(number(c.at("simulated")), unit),
                           shown(number(c.at("simulated_interval_95")), unit))
             : fmt::format("one run {}", shown(number(c.at("simulated")), unit));
  answer.statements.push_back(
      {"verification",
       fmt::format("point {}, {}; {} sd {} the prediction {} ± {} (sd{})", id, simulated,
                   rounded(std::abs(standardised), 2), standardised >= 0 ? "above" : "below",
                   shown(c.at("predicted"), unit), shown(c.at("sd"), unit),
                   n >= 2 ? fmt::format(" of a mean of {} runs", n) : "")});
  const double boiled = number(v.value("boiled_fraction", json()));
  if (boiled > 0.0) {
    answer.warnings.push_back(fmt::format(
        "at the recommended settings {} % of the scanned region's particles exceeded the boiling "
        "point on the verification {}: the model has no evaporation, so temperatures there, and "
        "the responses that follow from them, are not physical; bound boiled_fraction with an "
        "optimize.constraint (max = 0) or lower the energy density",
        rounded(100.0 * boiled, 2), n >= 2 ? fmt::format("beds (mean of {})", n) : "run"));
  }
  if (std::abs(standardised) > kVerificationMisfit) {
    answer.warnings.push_back(fmt::format(
        "the verification lies {} sd from the prediction: the surrogate misjudges the optimum; "
        "add refinement rounds (optimize.rounds) or design points",
        rounded(std::abs(standardised), 2)));
  }
  for (const json& constraint : v.value("constraints", json::array())) {
    if (constraint.at("satisfied").get<bool>()) continue;
    const std::string response = constraint.at("response");
    const std::string limit_unit = response_unit(optimum, response);
    std::string limits;
    if (!constraint.at("min").is_null())
      limits = "at least " + shown(constraint.at("min"), limit_unit);
    if (!constraint.at("max").is_null()) {
      limits +=
          (limits.empty() ? "at most " : ", at most ") + shown(constraint.at("max"), limit_unit);
    }
    answer.warnings.push_back(
        fmt::format("the verification run's {}, {}, misses its limit ({})", response,
                    shown(number(constraint.at("simulated")), limit_unit), limits));
  }
}

/// The objective surrogate's leave-one-out Q² and the noise of one run against the factors'
/// effect (optimum.json `objective_model`).
void add_model(const json& optimum, const std::string& objective, Answer& answer) {
  if (!optimum.contains("objective_model")) return;
  const json& m = optimum.at("objective_model");
  const std::string unit = response_unit(optimum, objective);
  const double q2 = number(m.at("loo_q2"));
  answer.statements.push_back(
      {"surrogate of " + objective,
       fmt::format("{} from {} points, leave-one-out Q² {}", m.at("model").get<std::string>(),
                   m.at("points").get<int>(), rounded(q2, kDigits))});
  if (!(q2 >= kPoorFitQ2)) {
    answer.warnings.push_back(fmt::format(
        "the surrogate of {} predicts left-out points poorly (leave-one-out Q² {}, below {}): "
        "take the settings as a first guess; add design points or replicates",
        objective, rounded(q2, kDigits), kPoorFitQ2));
  }
  const int replicates = m.at("replicates");
  const json& noise = m.at("noise");
  const double p = noise.contains("anova_p") ? number(noise.at("anova_p")) : NAN;
  const bool distinguishable = noise.at("distinguishable");
  answer.statements.push_back(
      {"noise",
       fmt::format("sd {} per run ({}) against a factor effect sd of {}{}",
                   shown(noise.at("noise_sd"), unit),
                   replicates >= 2 ? fmt::format("from {} replicate beds per point", replicates)
                                   : "the model's estimate; one bed per point",
                   shown(noise.at("signal_sd"), unit),
                   std::isfinite(p) ? fmt::format(" (ANOVA p = {:.2g})", p) : "")});
  if (!distinguishable) {
    answer.warnings.push_back(fmt::format(
        "the factors' effect on {} is not distinguishable from the noise: run more replicates "
        "(campaign.replicates) or a larger bed",
        objective));
  }
  if (replicates < 2) {
    answer.warnings.push_back(
        "each point ran on one bed, so the bed-to-bed noise is not measured: "
        "campaign.replicates = 3 measures it");
  }
}

/// " (past the largest value it can take, 1)" when a predicted `value` of the objective lies
/// outside the range optimum.json gives it (a fraction above 1): the surrogate's extrapolation,
/// said rather than clipped. Empty inside it, and for records without a range.
std::string past_range(double value, const json& optimum) {
  const json& objective = optimum.at("objective_response");
  if (!objective.contains("range")) return "";
  const std::string unit = objective.value("unit", std::string());
  const json& bounds = objective.at("range");
  if (!bounds.at(0).is_null() && value < bounds.at(0).get<double>()) {
    return " (past the smallest value it can take, " + shown(bounds.at(0), unit) + ")";
  }
  if (!bounds.at(1).is_null() && value > bounds.at(1).get<double>()) {
    return " (past the largest value it can take, " + shown(bounds.at(1), unit) + ")";
  }
  return "";
}

/// What the second goal costs (optimum.json `trade_off`): the front's two ends and where the
/// recommended settings sit between them.
void add_trade_off(const json& optimum, const std::string& objective, Answer& answer) {
  if (!optimum.contains("trade_off")) return;
  const json& t = optimum.at("trade_off");
  const std::string name = t.at("response"), unit = t.value("unit", std::string());
  const std::string objective_unit = response_unit(optimum, objective);
  const json& front = t.at("front");
  if (front.empty()) {
    answer.statements.push_back(
        {"trade-off",
         fmt::format("no front of {} against {}: no level of it could be met", objective, name)});
    return;
  }
  const json &first = front.front(), &last = front.back();
  const double at_optimum = t.at("at_optimum");
  answer.statements.push_back(
      {"trade-off",
       fmt::format("along the front of {} points (tables/pareto.csv), {} from {} to {} goes with "
                   "{} from {}{} to {}{}; the recommended settings give {} {}",
                   front.size(), name, shown(first.at("trade_off"), unit),
                   shown(last.at("trade_off"), unit), objective,
                   shown(first.at("objective"), objective_unit),
                   past_range(first.at("objective"), optimum),
                   shown(last.at("objective"), objective_unit),
                   past_range(last.at("objective"), optimum), name, shown(at_optimum, unit))});
  // A front point within one run's noise of the optimum's objective is as good as far as the
  // campaign can tell; one with a clearly better trade-off is worth saying.
  const json& predicted = optimum.at("predicted").at(objective);
  const double best = predicted.at("mean"), sd = predicted.at("sd");
  const bool maximise = optimum.at("objective_response").at("sense") == "maximize";
  const bool more_is_better = t.at("sense") == "maximize";
  const json* alternative = nullptr;
  for (const json& p : front) {
    const double value = p.at("objective");
    if (maximise ? value < best - sd : value > best + sd) continue;
    const double traded = p.at("trade_off");
    const double reference =
        alternative ? (*alternative).at("trade_off").get<double>() : at_optimum;
    if (more_is_better ? traded > reference : traded < reference) alternative = &p;
  }
  if (alternative == nullptr || std::abs(alternative->at("trade_off").get<double>() - at_optimum) <=
                                    kClearlyBetterTradeOff * std::abs(at_optimum)) {
    return;
  }
  const json units = optimum.value("units", json::object());
  std::string where;
  for (const AnswerSetting& s : answer.settings) {  // in the order of the recommended settings
    if (s.position == "fixed") continue;
    where += fmt::format(
        "{}{} = {}", where.empty() ? "" : ", ", s.factor,
        shown(alternative->at("point").at(s.factor), units.value(s.factor, std::string())));
  }
  answer.statements.push_back(
      {"as good within the noise",
       fmt::format("{} gives {} {} (recommended: {}) at a predicted {} of {}, within the sd of "
                   "one run ({}) of the optimum's",
                   where, name, shown(alternative->at("trade_off"), unit), shown(at_optimum, unit),
                   objective, shown(alternative->at("objective"), objective_unit),
                   shown(sd, objective_unit))});
}

void add_better_point(const json& optimum, const std::string& objective, Answer& answer) {
  if (!optimum.contains("better_point_run")) return;
  const json& b = optimum.at("better_point_run");
  const std::string unit = response_unit(optimum, objective);
  const json units = optimum.value("units", json::object());
  std::string where;
  for (const auto& [factor, value] : b.at("point").items()) {
    where += fmt::format("{}{} = {}", where.empty() ? "" : ", ", factor,
                         shown(value, units.value(factor, std::string())));
  }
  const double p = number(b.at("p_value"));
  const int id = b.at("id").get<int>();
  const std::string mean = shown(b.at("mean"), unit);
  const std::string verified = shown(b.at("verification_mean"), unit);
  // A difference within the noise says the two are as good: the reader should see the run, but
  // is not told to act on it. A significant one, or one that cannot be judged, is a warning.
  if (std::isfinite(p) && !b.at("significant").get<bool>()) {
    answer.statements.push_back(
        {"already run",
         fmt::format("point {} ({}) gave {} {} against the verified optimum's {} (one-sided p = "
                     "{:.2g}: within the noise)",
                     id, where, objective, mean, verified, p)});
    return;
  }
  answer.warnings.push_back(fmt::format(
      "point {} already run ({}) is better than the verified optimum: {} {} against {} ({})", id,
      where, objective, mean, verified,
      std::isfinite(p) ? fmt::format("one-sided p = {:.2g}: significant", p)
                       : "no replicates: its significance is unknown"));
}

}  // namespace

std::string relation_words(const std::string& relation) {
  if (relation == "at_least") return "at least";
  if (relation == "at_most") return "at most";
  return relation;
}

std::vector<std::string> Answer::lines() const {
  std::vector<std::string> out;
  for (const AnswerStatement& s : statements) out.push_back(s.label + ": " + s.text);
  for (const std::string& w : warnings) out.push_back("warning: " + w);
  if (warnings.empty()) out.push_back("warnings: none");
  return out;
}

json Answer::to_json() const {
  json out = {{"settings", json::array()}, {"statements", json::array()}, {"warnings", warnings}};
  for (const AnswerSetting& s : settings) {
    out["settings"].push_back({{"factor", s.factor},
                               {"value", s.value},
                               {"unit", s.unit},
                               {"interval", s.low ? json{*s.low, *s.high} : json()},
                               {"position", s.position}});
  }
  for (const AnswerStatement& s : statements) {
    out["statements"].push_back({{"label", s.label}, {"text", s.text}});
  }
  return out;
}

Answer compose_answer(const json& optimum) {
  Answer answer;
  const json& objective = optimum.at("objective_response");
  const std::string name = objective.at("name");
  const std::string unit = objective.value("unit", std::string());
  answer.settings = settings_of(optimum);
  const double level =
      optimum.contains("interval") ? number(optimum.at("interval").at("level")) : 0.95;
  answer.statements.push_back({"recommended settings", settings_text(answer.settings, level)});
  const json& predicted = optimum.at("predicted").at(name);
  const double mean = predicted.at("mean"), sd = predicted.at("sd");
  answer.statements.push_back(
      {"predicted " + name, fmt::format("{}{} (the surrogate's {}; 95 % interval of one run {})",
                                        shown(mean, unit), past_range(mean, optimum),
                                        objective.at("sense") == "maximize" ? "maximum" : "minimum",
                                        range(mean - kZ95 * sd, mean + kZ95 * sd, unit))});
  if (!optimum.at("feasible").get<bool>()) {
    answer.warnings.push_back(
        "the constraints cannot all be met: the settings are the least infeasible found");
  }
  add_verification(optimum, name, answer);
  answer.statements.push_back({"limits", limits_text(optimum, answer.settings)});
  add_trade_off(optimum, name, answer);
  for (const AnswerSetting& s : answer.settings) {
    if (s.position != "lower" && s.position != "upper") continue;
    answer.warnings.push_back(
        fmt::format("{} is at the {} bound of the design: the best setting may lie beyond it; "
                    "widen its range",
                    s.factor, s.position));
  }
  add_model(optimum, name, answer);
  add_better_point(optimum, name, answer);
  return answer;
}

std::optional<Answer> read_answer(const std::filesystem::path& directory) {
  return read_record<Answer>(directory / "optimum.json", compose_answer);
}

}  // namespace dmls::reports
