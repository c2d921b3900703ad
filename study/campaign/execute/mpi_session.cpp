#include "mpi_session.hpp"

#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

namespace dmls::campaign {

MpiSession::MpiSession() {
  if (MPI_Init(nullptr, nullptr) != MPI_SUCCESS) throw std::runtime_error("MPI: cannot start");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; this is for the compiler
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

}  // namespace dmls::campaign
