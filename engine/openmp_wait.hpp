#pragma once
// How long libgomp's threads spin at a barrier before they sleep, set for the whole process.

namespace dmls::engine {

/// A thread of libgomp's team that reaches a barrier first spins 300,000 times before it sleeps
/// (libgomp's default where OMP_WAIT_POLICY is not set). On a busy machine the partner it waits
/// for is often descheduled, and the spinning takes the time slice the partner needs: a team of
/// two then ran 5 to 100 times slower than one thread until the thread governor chose
/// (docs/performance.md, "On a busy machine"). A spin of kShortSpinCount costs a quiet machine
/// nothing measurable and keeps the busy team's collapse within what the governor corrects.
///
/// libgomp reads its settings once, when it is loaded, before main and before anything a program
/// could set (an executable's .preinit_array runs before the C library has its environment), so
/// a program that wants the short spin must start again with it: this sets GOMP_SPINCOUNT and
/// executes the same program again (same process, same arguments; /proc/self/exe), where the
/// setting then holds. It returns without doing anything when GOMP_SPINCOUNT or OMP_WAIT_POLICY is
/// already set, the user's choice or the second start's, and returns too, with libgomp's default
/// in force, when the program cannot be executed again (no /proc). Call it first in main; it costs
/// one program start (about 25 ms here). Programs started from this one inherit the setting.
void start_again_with_short_openmp_spin(char** argv);

inline constexpr const char* kShortSpinCount = "2000";

}  // namespace dmls::engine
