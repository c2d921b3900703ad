#include "engine/openmp_wait.hpp"

#include <unistd.h>

#include <cstdlib>

namespace dmls::engine {

void start_again_with_short_openmp_spin(char** argv) {
  if (std::getenv("GOMP_SPINCOUNT") != nullptr || std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  if (setenv("GOMP_SPINCOUNT", kShortSpinCount, 0) != 0) return;
  execv("/proc/self/exe", argv);
  // Not executed again: this process keeps libgomp's default spin; the variable stays set so that
  // the programs it starts spin briefly.
}

}  // namespace dmls::engine
