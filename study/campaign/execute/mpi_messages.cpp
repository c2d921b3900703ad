#include "mpi_messages.hpp"

#include <mpi.h>

#include <stdexcept>
#include <thread>

namespace dmls::campaign::mpi {

namespace {

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: cannot ") + what);
}

Message received(const MPI_Status& status) {
  int count = 0;
  check(MPI_Get_count(&status, MPI_BYTE, &count), "size a message");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(count));
  check(MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "receive a message");
  return {nlohmann::json::from_cbor(bytes), status.MPI_SOURCE, status.MPI_TAG};
}

}  // namespace

void send(const nlohmann::json& body, int rank, Tag tag) {
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(body);
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::runtime_error("MPI: a message of more than 2 GiB cannot be sent");
  }
  check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, rank, tag, MPI_COMM_WORLD),
        "send a message");
}

Message receive(int rank) {
  MPI_Status status;
  check(MPI_Probe(rank < 0 ? MPI_ANY_SOURCE : rank, MPI_ANY_TAG, MPI_COMM_WORLD, &status),
        "wait for a message");
  return received(status);
}

std::optional<Message> receive_within(std::chrono::milliseconds wait) {
  // MPI_Probe would block for ever on a rank that died (no ULFM): poll, sleeping between probes.
  constexpr auto kPoll = std::chrono::milliseconds(5);
  const auto deadline = std::chrono::steady_clock::now() + wait;
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status),
          "look for a message");
    if (arrived) return received(status);
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(kPoll);
  }
}

}  // namespace dmls::campaign::mpi
