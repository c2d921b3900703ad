#include "calibration/calibration_plan.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

#include "campaign/plan/study_schema.hpp"
#include "config/schema.hpp"
#include "csv/csv_table.hpp"
#include "design/maximin_latin_hypercube.hpp"

namespace dmls::calibration {

namespace {

/// Every key any observation's setting names.
std::vector<std::string> setting_keys(const CalibrationSettings& settings) {
  std::set<std::string> keys;
  for (const Observation& o : settings.observations) {
    for (const config::Assignment& a : o.at.values) keys.insert(a.key);
    if (o.reference) {
      for (const config::Assignment& a : o.reference->values) keys.insert(a.key);
    }
  }
  return {keys.begin(), keys.end()};
}

/// `setting` with every key of `keys`, the input's value (written in SI) where it names none.
ProcessSetting with_every_key(const config::Config& config, const ProcessSetting& setting,
                              const std::vector<std::string>& keys) {
  ProcessSetting full;
  for (const std::string& key : keys) {
    const auto it = std::find_if(setting.values.begin(), setting.values.end(),
                                 [&](const config::Assignment& a) { return a.key == key; });
    if (it != setting.values.end()) {
      full.values.push_back(*it);
    } else {
      const double value = config.real(key);
      std::ostringstream written;
      written.precision(17);
      written << value;
      full.values.push_back({key, value, written.str()});
    }
  }
  return full;
}

double value_of(const ProcessSetting& s, const std::string& key) {
  for (const config::Assignment& a : s.values) {
    if (a.key == key) return a.value;
  }
  throw std::logic_error("the setting has no " + key);
}

}  // namespace

std::size_t CalibrationPlan::index_of(const ProcessSetting& setting) const {
  for (std::size_t s = 0; s < settings.size(); ++s) {
    bool same = true;
    for (const config::Assignment& a : setting.values) {
      same = same && value_of(settings[s], a.key) == a.value;
    }
    if (same) return s;
  }
  throw std::logic_error("a setting the plan does not hold: " + setting.text());
}

Eigen::VectorXd CalibrationPlan::point(const Eigen::VectorXd& theta, std::size_t s) const {
  Eigen::VectorXd x(static_cast<Eigen::Index>(factors.size()));
  x.head(theta.size()) = theta;
  for (std::size_t k = 0; k < varying.size(); ++k) {
    x(theta.size() + static_cast<Eigen::Index>(k)) = value_of(settings[s], varying[k]);
  }
  return x;
}

Eigen::MatrixXd CalibrationPlan::design_points() const {
  const Eigen::Index n = parameter_design.rows();
  Eigen::MatrixXd points(n * static_cast<Eigen::Index>(settings.size()),
                         static_cast<Eigen::Index>(factors.size()));
  for (std::size_t s = 0; s < settings.size(); ++s) {
    for (Eigen::Index i = 0; i < n; ++i) {
      points.row(static_cast<Eigen::Index>(s) * n + i) =
          point(parameter_design.row(i).transpose(), s).transpose();
    }
  }
  return points;
}

CalibrationPlan make_calibration_plan(const config::Config& config,
                                      const CalibrationSettings& settings) {
  CalibrationPlan plan;
  const std::vector<std::string> keys = setting_keys(settings);
  const auto add = [&](const ProcessSetting& s) {
    const ProcessSetting full = with_every_key(config, s, keys);
    if (std::find(plan.settings.begin(), plan.settings.end(), full) == plan.settings.end()) {
      plan.settings.push_back(full);
    }
  };
  for (const Observation& o : settings.observations) add(o.at);
  for (const Observation& o : settings.observations) {
    if (o.reference) add(*o.reference);
  }
  for (const Parameter& p : settings.parameters) {
    plan.factors.push_back(p.key);
    plan.factor_min.push_back(p.prior.lower);
    plan.factor_max.push_back(p.prior.upper);
  }
  for (const std::string& key : keys) {
    double low = value_of(plan.settings.front(), key), high = low;
    for (const ProcessSetting& s : plan.settings) {
      low = std::min(low, value_of(s, key));
      high = std::max(high, value_of(s, key));
    }
    if (low == high) {
      plan.constant.push_back(plan.settings.front().values[static_cast<std::size_t>(
          std::find_if(plan.settings.front().values.begin(), plan.settings.front().values.end(),
                       [&](const config::Assignment& a) { return a.key == key; }) -
          plan.settings.front().values.begin())]);
      continue;
    }
    plan.varying.push_back(key);
    plan.factors.push_back(key);
    plan.factor_min.push_back(low);
    plan.factor_max.push_back(high);
  }
  const int k = static_cast<int>(settings.parameters.size());
  const Eigen::MatrixXd unit =
      design::maximin_latin_hypercube(settings.samples, k, settings.seed).points;
  plan.parameter_design.resize(unit.rows(), k);
  for (int j = 0; j < k; ++j) {
    const optimizer::Prior& p = settings.parameters[static_cast<std::size_t>(j)].prior;
    plan.parameter_design.col(j) = p.lower + (p.upper - p.lower) * unit.col(j).array();
  }
  return plan;
}

/// Sets `dotted` ("laser.speed") in `root` to `value`, making its table when needed.
void set_key(toml::table& root, const std::string& dotted, double value) {
  const auto dot = dotted.find('.');
  toml::table* section = root[dotted.substr(0, dot)].as_table();
  if (section == nullptr) {
    root.insert_or_assign(dotted.substr(0, dot), toml::table{});
    section = root[dotted.substr(0, dot)].as_table();
  }
  section->insert_or_assign(dotted.substr(dot + 1), value);
}

std::string campaign_text(const std::string& input_text, const CalibrationSettings& settings,
                          const CalibrationPlan& plan, const std::string& name,
                          const std::filesystem::path& points_file, bool fit) {
  toml::table root = toml::parse(input_text);
  root.erase("calibration");
  for (const config::Assignment& a : plan.constant) set_key(root, a.key, a.value);
  root.insert_or_assign(
      "campaign", toml::table{{"name", name},
                              {"seed", static_cast<std::int64_t>(settings.seed)},
                              {"replicates", static_cast<std::int64_t>(settings.replicates)}});
  root.insert_or_assign("design",
                        toml::table{{"method", campaign::kListedDesign},
                                    {"points", std::filesystem::absolute(points_file).string()}});
  toml::array factors;
  for (std::size_t j = 0; j < plan.factors.size(); ++j) {
    factors.push_back(toml::table{
        {"key", plan.factors[j]}, {"min", plan.factor_min[j]}, {"max", plan.factor_max[j]}});
  }
  root["design"].as_table()->insert_or_assign("factor", std::move(factors));
  if (fit) {
    std::set<std::string> responses;
    for (const Observation& o : settings.observations) responses.insert(o.response);
    std::string list;
    for (const std::string& r : responses) list += (list.empty() ? "" : ", ") + r;
    root.insert_or_assign("surrogate", toml::table{{"responses", list}, {"model", "kriging"}});
  }
  root.insert_or_assign("report", toml::table{{"paraview", false}});
  std::ostringstream text;
  text << root;
  return text.str() + "\n";
}

void write_points(const CalibrationPlan& plan, const Eigen::MatrixXd& points,
                  const std::filesystem::path& file) {
  csv::CsvTable table(plan.factors);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    std::vector<csv::CsvCell> row;
    for (Eigen::Index j = 0; j < points.cols(); ++j) row.emplace_back(points(i, j));
    table.add_row(std::move(row));
  }
  std::filesystem::create_directories(file.parent_path());
  table.write(file);
}

}  // namespace dmls::calibration
