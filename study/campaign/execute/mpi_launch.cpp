#include "mpi_launch.hpp"

#include <algorithm>
#include <cstdlib>

namespace dmls::campaign {

int mpi_launch_size() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* value = std::getenv(variable)) return std::max(1, std::atoi(value));
  }
  return 1;
}

}  // namespace dmls::campaign
