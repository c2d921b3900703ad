#pragma once
// The plumbing between our code and NLopt: algorithms by name, std::function objectives, and
// runs that treat "round-off limited" as the usable result it is.

#include <functional>
#include <nlopt.hpp>
#include <string>
#include <vector>

namespace dmls::optimizer {

/// An objective or constraint of the NLopt variables; no gradients are ever requested.
using NloptFunction = std::function<double(const std::vector<double>&)>;

/// The NLopt algorithm with this name ("GN_DIRECT_L", "LN_COBYLA", ...). Throws
/// std::invalid_argument for an unknown name, or one that needs gradients, which surrogates here
/// do not provide.
nlopt::algorithm algorithm_from_name(const std::string& name);

/// The name algorithm_from_name accepts.
std::string nlopt_name(nlopt::algorithm algorithm);

/// Adapts a NloptFunction passed as NLopt's data pointer; it must outlive the optimisation.
double call_nlopt_function(const std::vector<double>& x, std::vector<double>& gradient,
                           void* function);

struct NloptRun {
  std::vector<double> x{};
  double value = 0.0;
  nlopt::result result = nlopt::FAILURE;
};

/// Runs the optimiser from `start`. A round-off-limited stop returns its best point; other
/// failures throw.
NloptRun run_nlopt(nlopt::opt& optimiser, std::vector<double> start);

}  // namespace dmls::optimizer
