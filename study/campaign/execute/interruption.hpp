#pragma once
// Stopping a campaign at the next safe point when the user presses Ctrl-C (SIGINT) or a
// scheduler asks it to end (SIGTERM).
//
// A simulation cannot be left half-way with anything to show for it, but a finished one is a
// record that survives any stop. So the first signal lets the running simulations finish, starts
// no other, and ends the run with a line saying what was kept and how to resume; a second
// signal ends the program at once (the records already written are whole either way, and an
// interrupted bed is poured again on resume).

#include <filesystem>
#include <stdexcept>
#include <string>

namespace dmls::campaign {

/// Installs handlers for SIGINT and SIGTERM that record the first signal, say on standard error
/// that the run is stopping, and restore the default action for a second one.
void catch_stop_signals();

/// For a run with no safe point to stop at (one simulation, or a campaign under mpirun, which
/// ends every rank itself): SIGINT and SIGTERM end the program at once with 128 + the signal,
/// after writing `message` (what is left, what to do) to standard error and, when given, to the
/// end of `log` (under mpirun a dying rank's standard error may never reach the terminal). Since
/// a rerun replaces its outputs, nothing of the stopped run stands in its way.
void end_at_stop_signals(const std::string& message, const std::filesystem::path& log = {});

/// For a worker rank under mpirun: SIGINT and SIGTERM are left to rank 0, which says what the
/// store keeps before mpirun ends the job (a worker that died of the signal at once made mpirun
/// kill rank 0 before it could). mpirun's SIGKILL ends the workers after it.
void leave_stop_signals_to_rank_zero();

/// The signal that asked the run to stop (SIGINT, SIGTERM), or 0.
int stop_signal();

/// Thrown by the runner when a stop signal ended the run early.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  /// The exit status a shell gives a process ended by the signal: 128 + its number.
  int exit_code() const { return 128 + signal_; }

 private:
  int signal_;
};

}  // namespace dmls::campaign
