#pragma once
// Has a set of Markov chains converged, and how many independent draws are they worth?
//
// A posterior's mean from 20000 correlated draws is as precise as one from the effective sample
// size of independent draws, which can be a few hundred; and chains that have not forgotten their
// different starts disagree, which split-R-hat measures. Both follow Gelman et al., Bayesian Data
// Analysis, 3rd ed. (BDA3), section 11.4-11.5, as Stan computes them (no rank normalisation).

#include <Eigen/Core>

namespace dmls::optimizer {

/// The effective sample size of one scalar over several chains: draws(t, c) is draw t of chain c,
/// every chain the same length. Each chain is split in halves (the middle draw of an odd length
/// dropped), the autocorrelation ρ_t of the combined halves is 1 - (W - mean of the halves'
/// autocovariances at lag t) / var⁺, and the sum is truncated by Geyer's initial monotone sequence
/// (pairs ρ_2k + ρ_2k+1 summed while positive, made non-increasing): ESS = M N / τ with
/// τ = -1 + 2 Σ_k (ρ_2k + ρ_2k+1), M N the number of draws kept, capped at M N log10(M N) as Stan
/// does. NaN when every draw is the same, or for fewer than 4 draws per chain.
double effective_sample_size(const Eigen::MatrixXd& draws);

/// Split-R-hat (BDA3 eq. 11.4) of one scalar, draws as for effective_sample_size: each chain split
/// in halves, W the mean within-half variance, B / N the variance of the half means,
/// var⁺ = (N - 1) / N W + B / N, R-hat = √(var⁺ / W). Near 1 when the chains agree; infinite when
/// every half is constant but they differ, NaN when every draw is the same or for fewer than 4
/// draws per chain.
double split_r_hat(const Eigen::MatrixXd& draws);

}  // namespace dmls::optimizer
