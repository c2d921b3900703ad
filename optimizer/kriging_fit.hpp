#pragma once
// Kriging hyperparameters by maximum likelihood.
//
// The likelihood over length-scales is multimodal — users of other kriging tools meet bad local
// optima — so it is maximised from several Sobol'-spread starts, each polished by BOBYQA.

#include <memory>

#include "optimizer/kriging.hpp"

namespace dmls::optimizer {

/// How to fit a kriging model. Length-scales are in unit-cube coordinates.
struct KrigingOptions {
  KrigingForm form{};
  bool estimate_nugget = false;  ///< for noisy responses; otherwise the model interpolates
  int starts = 8;                ///< local searches from Sobol' points of the log-parameter box
  int evaluations_per_start = 400;
  double min_length_scale = 1e-2;
  double max_length_scale = 1e1;
  double min_nugget = 1e-10;
  double max_nugget = 1.0;
};

/// Kriging with the length-scales (and nugget) maximising the concentrated likelihood; the
/// process variance is its closed-form maximiser. Deterministic. Throws std::invalid_argument for
/// too few points or a constant response.
std::unique_ptr<Kriging> fit_kriging(TrainingData data, const KrigingOptions& options = {});

}  // namespace dmls::optimizer
