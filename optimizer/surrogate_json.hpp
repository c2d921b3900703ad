#pragma once
// The surrogate.json format: everything needed to predict without the campaign's store.
//
// Every model writes the same header (format, model, factors, training data, leave-one-out
// metrics) and adds its own section; reading refits the model with the stored hyperparameters,
// which reproduces its predictions exactly because the fit is deterministic and JSON numbers
// round-trip doubles.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "optimizer/surrogate.hpp"

namespace dmls::optimizer {

/// The header shared by every model's record; `model` names the kind for surrogate_from_json.
nlohmann::json surrogate_record(const Surrogate& surrogate, const std::string& model);
/// The factors and training data of a record, with the responses' noise when it was recorded;
/// records without it (written before noise was recorded, or of data without known noise) read
/// as noise unknown.
TrainingData training_data_from_json(const nlohmann::json& record);
/// The model a record describes. Throws std::invalid_argument for a malformed record or an
/// unknown model.
std::unique_ptr<Surrogate> surrogate_from_json(const nlohmann::json& record);

}  // namespace dmls::optimizer
