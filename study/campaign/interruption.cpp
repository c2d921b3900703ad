#include "campaign/interruption.hpp"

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

extern "C" void on_end_signal(int signal) {
  [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, end_message, end_message_size);
  _exit(128 + signal);
}

}  // namespace

void end_at_stop_signals(const std::string& message) {
  const std::string line = "\n" + message + "\n";
  end_message_size = std::min(line.size(), sizeof end_message);
  std::memcpy(end_message, line.data(), end_message_size);
  std::signal(SIGINT, on_end_signal);
  std::signal(SIGTERM, on_end_signal);
}

void catch_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

int stop_signal() {
  return stop_requested.load();
}

}  // namespace dmls::campaign
