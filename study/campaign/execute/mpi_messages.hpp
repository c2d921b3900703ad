#pragma once
// The messages between a campaign's MPI ranks: JSON documents sent as CBOR bytes, so that files
// (a bed's snapshot, a point's outputs) travel as binary fields of the same message as the record.
//
// Rank 0 sends jobs and, at the end, a stop; workers send one result per job and, while the job
// runs, a heartbeat every second, so that rank 0 can tell a rank that died from one that works.

#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>

namespace dmls::campaign::mpi {

enum Tag : int { kJob = 1, kResult = 2, kStop = 3, kHeartbeat = 4 };

struct Message {
  nlohmann::json body;
  int source = 0;
  int tag = 0;
};

void send(const nlohmann::json& body, int rank, Tag tag);
/// Waits for the next message from `rank`, or from any rank when `rank` is negative.
Message receive(int rank = -1);
/// The next message from any rank if one arrives within `wait`.
std::optional<Message> receive_within(std::chrono::milliseconds wait);

}  // namespace dmls::campaign::mpi
