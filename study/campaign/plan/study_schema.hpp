#pragma once
// The schema of dmls-study's input files, with the names that belong to the layers above
// config/: the responses (campaign/plan/responses.hpp), the design methods
// (design/design_method.hpp and the listed design) and the surrogate models
// (optimizer/model_selection.hpp). Each list is kept once, by the code that implements its entries,
// and the schema offers exactly those names; campaign/ is the lowest layer that sees all three.

#include <string>
#include <vector>

#include "config/schema.hpp"

namespace dmls::campaign {

/// design.method's word for points listed in a file (design.points, in factor units) rather
/// than drawn by a design method on the unit cube.
inline constexpr const char* kListedDesign = "list";

/// The design methods' names (design::design_methods()), then kListedDesign.
std::vector<std::string> design_names();

/// The schema every input file is read with (`simulate`, campaigns, calibration, `check`,
/// `reference`).
const config::Schema& study_schema();

}  // namespace dmls::campaign
