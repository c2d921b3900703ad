#include "optimizer/surrogate_json.hpp"

#include <stdexcept>
#include <vector>

#include "optimizer/kriging.hpp"
#include "optimizer/polynomial_surface.hpp"

namespace dmls::optimizer {
namespace {

constexpr const char* format_name = "dmls-surrogate";
constexpr int format_version = 1;

nlohmann::json vector_json(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

Eigen::VectorXd vector_from_json(const nlohmann::json& array) {
  const auto values = array.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) rows.push_back(vector_json(m.row(i).transpose()));
  return rows;
}

Eigen::MatrixXd matrix_from_json(const nlohmann::json& rows, Eigen::Index columns) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), columns);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    const Eigen::VectorXd row = vector_from_json(rows.at(static_cast<std::size_t>(i)));
    if (row.size() != columns) {
      throw std::invalid_argument("training point " + std::to_string(i) + " has " +
                                  std::to_string(row.size()) + " values, expected " +
                                  std::to_string(columns));
    }
    m.row(i) = row.transpose();
  }
  return m;
}

nlohmann::json factors_json(const FactorSpace& space) {
  nlohmann::json factors = nlohmann::json::array();
  for (const Factor& f : space.factors()) {
    factors.push_back({{"name", f.name},
                       {"min", f.bounds.min},
                       {"max", f.bounds.max},
                       {"log_scale", f.bounds.log_scale}});
  }
  return factors;
}

FactorSpace factors_from_json(const nlohmann::json& factors) {
  std::vector<Factor> list;
  for (const nlohmann::json& f : factors) {
    list.push_back(
        {f.at("name").get<std::string>(),
         {f.at("min").get<double>(), f.at("max").get<double>(), f.at("log_scale").get<bool>()}});
  }
  return FactorSpace(std::move(list));
}

/// x and y, and the noise only when it is known: records of data without it keep their old form.
nlohmann::json training_json(const TrainingData& data) {
  nlohmann::json training = {{"x", matrix_json(data.x())}, {"y", vector_json(data.y())}};
  if (data.has_noise()) {
    training["noise_variance"] = vector_json(data.noise_variance());
    training["replicates"] = vector_json(data.replicates());
  }
  return training;
}

nlohmann::json validation_json(const Validation& v) {
  return {{"rmse", v.rmse},
          {"q2", v.q2},
          {"prediction", vector_json(v.prediction)},
          {"residual", vector_json(v.residual)},
          {"sd", vector_json(v.sd)},
          {"standardised_residual", vector_json(v.standardised)}};
}

void check_format(const nlohmann::json& record) {
  if (!record.is_object() || record.value("format", "") != format_name ||
      record.value("version", 0) != format_version) {
    throw std::invalid_argument(std::string("not a surrogate record: expected \"format\": \"") +
                                format_name + "\", \"version\": " + std::to_string(format_version) +
                                "; write it with Surrogate::to_json");
  }
}

std::unique_ptr<Surrogate> model_from_json(const nlohmann::json& record) {
  const auto model = record.at("model").get<std::string>();
  if (model == "kriging") return Kriging::from_json(record);
  for (const char* polynomial : {"constant", "linear", "interactions", "quadratic"}) {
    if (model == polynomial) return PolynomialSurface::from_json(record);
  }
  throw std::invalid_argument("unknown model '" + model +
                              "' in a surrogate record; expected kriging, constant, linear, "
                              "interactions or quadratic");
}

}  // namespace

nlohmann::json surrogate_record(const Surrogate& surrogate, const std::string& model) {
  const TrainingData& data = surrogate.data();
  return {{"format", format_name},
          {"version", format_version},
          {"model", model},
          {"name", surrogate.name()},
          {"factors", factors_json(data.space())},
          {"training", training_json(data)},
          {"loo", validation_json(surrogate.leave_one_out())}};
}

TrainingData training_data_from_json(const nlohmann::json& record) {
  FactorSpace space = factors_from_json(record.at("factors"));
  const nlohmann::json& training = record.at("training");
  Eigen::MatrixXd x = matrix_from_json(training.at("x"), space.dimension());
  Eigen::VectorXd y = vector_from_json(training.at("y"));
  if (!training.contains("noise_variance")) {
    return TrainingData(std::move(space), std::move(x), std::move(y));
  }
  return TrainingData(std::move(space), std::move(x), std::move(y),
                      vector_from_json(training.at("noise_variance")),
                      vector_from_json(training.at("replicates")));
}

std::unique_ptr<Surrogate> surrogate_from_json(const nlohmann::json& record) {
  try {
    check_format(record);
    return model_from_json(record);
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(std::string("malformed surrogate record: ") + error.what() +
                                "; write it with Surrogate::to_json");
  }
}

}  // namespace dmls::optimizer
