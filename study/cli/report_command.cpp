#include "report_command.hpp"

#include <spdlog/spdlog.h>

#include <iostream>

#include "cli/command_line.hpp"
#include "reports/answer.hpp"
#include "reports/report.hpp"

#ifndef DMLS_VERSION
#error "DMLS_VERSION must be defined by the build"
#endif

namespace dmls::cli {

namespace {

/// The campaign's answer on standard output, the last thing a run prints: it is the result, so
/// --quiet, which silences the log, keeps it. The debug lines put it in campaign.log too (the
/// terminal shows the log from info up).
void print_answer(const std::filesystem::path& directory) {
  const std::optional<reports::Answer> answer = reports::read_answer(directory);
  if (!answer) return;
  std::cout << "The answer (" << (directory / "optimum.json").string() << "):\n";
  for (const std::string& line : answer->lines()) {
    std::cout << "  " << line << '\n';
    spdlog::debug("answer: {}", line);
  }
  std::cout << std::flush;
}

}  // namespace

int write_report_logged(const std::filesystem::path& directory) {
  try {
    const reports::ReportOutcome outcome = reports::write_report(
        directory, {std::string("dmls-study ") + DMLS_VERSION, reports::find_gnuplot()});
    for (const std::string& note : outcome.notes) spdlog::warn("report: {}", note);
    for (const std::string& skipped : outcome.skipped_plots) {
      spdlog::warn("report: plot skipped: {}", skipped);
    }
    if (!outcome.html.empty()) spdlog::info("wrote {}", outcome.html.string());
    print_answer(directory);
    return kSuccess;
  } catch (const reports::ReportError& bad_directory) {
    spdlog::error("{}", bad_directory.what());
    return kBadInput;
  } catch (const std::exception& failure) {
    spdlog::error("report of {}: {}", directory.string(), failure.what());
    return kRunFailed;
  }
}

}  // namespace dmls::cli
