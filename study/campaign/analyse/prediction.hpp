#pragma once
// `dmls-study predict DIR --set laser.hatch=0.12mm`: the campaign's surrogates at a chosen point.
//
// Reads only surrogate.json (and optimum.json for defaults), so a finished campaign answers
// questions without its store of simulations. Factors not set take the optimum's value when the
// campaign has one, else the centre of the design; the output says which.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dmls::campaign {

/// A request the campaign's surrogates cannot answer: no surrogate.json, an unknown factor or
/// response, a value that is not a quantity of the factor's unit. what() is meant for the user.
class PredictionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The text printed by `predict`: the point (each factor with where its value came from) and
/// each response's mean and sd. `assignments` are "key=value" with an optional unit; `response`
/// restricts the table to one response.
std::string predict_text(const std::filesystem::path& directory,
                         const std::vector<std::string>& assignments,
                         const std::optional<std::string>& response);

}  // namespace dmls::campaign
