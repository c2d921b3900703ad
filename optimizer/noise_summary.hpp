#pragma once
// How large a surrogate's factor effect is next to the noise of the response.
//
// A model fitted to noisy data always has some trend; whether it is worth optimising depends on
// how much the mean moves across the factor space compared with how much one measurement
// scatters. With replicates, one-way ANOVA (anova.hpp) is the model-free test; this summary serves
// any surrogate, replicated or not.

#include "optimizer/surrogate.hpp"

namespace dmls::optimizer {

/// The signal and noise of a surrogate, in response units.
struct NoiseSummary {
  double noise_sd = 0.0;   ///< of one run: sqrt(Prediction::noise_variance), 0 for interpolators
  double signal_sd = 0.0;  ///< of the surrogate's mean over a Sobol' sample of the factor space
  double ratio = 0.0;      ///< signal_sd / noise_sd, infinite when noise_sd is 0
  /// signal_sd >= distinguishable_multiple × noise_sd / sqrt(mean replicates): see below.
  bool distinguishable = false;
};

/// Two points drawn at random from the space differ in mean by sqrt(2) signal_sd on average (root
/// mean square), and two point means of n runs differ by noise alone within 1.96 sqrt(2) noise_sd /
/// sqrt(n) 95 % of the time (Fisher's least significant difference; Montgomery, Design and
/// Analysis of Experiments, sect. 3.5.7). The effect is distinguishable when the typical
/// difference reaches that bound: signal_sd >= 1.96 noise_sd / sqrt(n), rounded to 2, with n the
/// data's mean replicate count (1 without replicates).
constexpr double distinguishable_multiple = 2.0;

/// The summary of `model` with its mean sampled at `samples` Sobol' points of its factor space
/// (1024 resolve the sd of a smooth response to about a percent). Throws std::invalid_argument
/// for fewer than 2 samples.
NoiseSummary noise_summary(const Surrogate& model, int samples = 1024);

}  // namespace dmls::optimizer
