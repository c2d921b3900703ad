#pragma once
// The mechanics validation cases (issue 3): each returns its rows for a given size.

#include "validation/validation_case.hpp"

namespace dmls::validation {

ValidationReport restitution_case(Size size);
ValidationReport contact_duration_case(Size size);
ValidationReport oblique_impact_case(Size size);
ValidationReport energy_conservation_case(Size size);
ValidationReport packing_case(Size size);
ValidationReport beverloo_case(Size size);
ValidationReport hopper_case(Size size);
ValidationReport hopper_pyramid_case(Size size);
ValidationReport repose_case(Size size);

}  // namespace dmls::validation
