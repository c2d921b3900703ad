#include "campaign/execute/interruption.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstring>

namespace dmls::campaign {

namespace {

std::atomic<int> stop_requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "set from a signal handler");

extern "C" void on_stop_signal(int signal) {
  stop_requested.store(signal);
  std::signal(signal, SIG_DFL);
  // write(2) is async-signal-safe; stdio and spdlog are not.
  const char message[] =
      "\ninterrupt: finishing the running simulations, starting no other (again: stop at once; "
      "finished records are kept either way)\n";
  [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, message, sizeof message - 1);
}

/// end_at_stop_signals' message, copied before the handler is installed: a handler may not
/// allocate.
char end_message[1024];
std::size_t end_message_size = 0;
/// The log the message goes to as well, opened before the handler is installed, or -1.
int end_log = -1;

extern "C" void on_end_signal(int signal) {
  // The log first: under mpirun the rank may be killed while its standard error, a pipe to
  // mpirun, is written.
  [[maybe_unused]] ssize_t written = 0;
  if (end_log >= 0) written = write(end_log, end_message, end_message_size);
  written = write(STDERR_FILENO, end_message, end_message_size);
  _exit(128 + signal);
}

}  // namespace

void end_at_stop_signals(const std::string& message, const std::filesystem::path& log) {
  const std::string line = "\n" + message + "\n";
  end_message_size = std::min(line.size(), sizeof end_message);
  std::memcpy(end_message, line.data(), end_message_size);
  if (!log.empty()) end_log = open(log.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  std::signal(SIGINT, on_end_signal);
  std::signal(SIGTERM, on_end_signal);
}

void catch_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

void leave_stop_signals_to_rank_zero() {
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
}

int stop_signal() {
  return stop_requested.load();
}

}  // namespace dmls::campaign
