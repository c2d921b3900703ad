#include "command_line.hpp"
#include "engine/openmp_wait.hpp"

int main(int argc, char** argv) {
  dmls::engine::start_again_with_short_openmp_spin(argv);
  return dmls::cli::run(argc, argv);
}
