#pragma once
// k-fold cross-validation: the honest check that also re-estimates hyperparameters.
//
// Closed-form leave-one-out keeps a model's hyperparameters fixed; refitting on each fold with
// the factory shows what happens when they are estimated without the held-out points too.

#include "optimizer/surrogate.hpp"

namespace dmls::optimizer {

/// Splits the points into `folds` groups of near-equal size (a seeded shuffle), fits `fit` to all
/// but each group and predicts it. The sd of each prediction includes the model's noise
/// variance. Throws std::invalid_argument for folds outside [2, n] or a fold the factory cannot
/// fit (naming the fold).
Validation k_fold(const TrainingData& data, const SurrogateFactory& fit, int folds,
                  unsigned long seed = 1);

}  // namespace dmls::optimizer
