#include "optimizer/nlopt_support.hpp"

#include <stdexcept>

namespace dmls::optimizer {

nlopt::algorithm algorithm_from_name(const std::string& name) {
  const int found = static_cast<int>(nlopt_algorithm_from_string(name.c_str()));
  if (found < 0 || found >= NLOPT_NUM_ALGORITHMS) {
    throw std::invalid_argument(
        "unknown NLopt algorithm '" + name +
        "'; use an NLopt name such as GN_DIRECT_L, GN_ISRES, G_MLSL_LDS, LN_COBYLA or LN_BOBYQA");
  }
  if (name.size() > 1 && name[1] == 'D') {
    throw std::invalid_argument("NLopt algorithm '" + name +
                                "' needs gradients, which surrogates here do not provide; use a "
                                "derivative-free one (GN_... or LN_...)");
  }
  return static_cast<nlopt::algorithm>(found);
}

std::string nlopt_name(nlopt::algorithm algorithm) {
  return nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(algorithm));
}

double call_nlopt_function(const std::vector<double>& x, std::vector<double>& /*gradient*/,
                           void* function) {
  return (*static_cast<const NloptFunction*>(function))(x);
}

NloptRun run_nlopt(nlopt::opt& optimiser, std::vector<double> start) {
  NloptRun run{std::move(start), 0.0, nlopt::FAILURE};
  try {
    run.result = optimiser.optimize(run.x, run.value);
  } catch (const nlopt::roundoff_limited&) {
    run.result = nlopt::ROUNDOFF_LIMITED;
    run.value = optimiser.last_optimum_value();
  }
  return run;
}

}  // namespace dmls::optimizer
