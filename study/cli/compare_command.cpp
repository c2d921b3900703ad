#include "compare_command.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "cli/command_line.hpp"
#include "csv/text_file.hpp"
#include "reports/compare_report.hpp"
#include "reports/report_error.hpp"

namespace dmls::cli {

int compare_command(const std::filesystem::path& first, const std::filesystem::path& second,
                    const std::filesystem::path& page) {
  reports::Comparison comparison;
  try {
    comparison = reports::compare_outputs(first, second);
  } catch (const reports::ReportError& not_comparable) {
    std::cerr << fmt::format("dmls-study compare: error: {}\n", not_comparable.what());
    return kBadInput;
  }
  std::cout << reports::comparison_text(comparison) << std::flush;
  try {
    if (page.has_parent_path()) std::filesystem::create_directories(page.parent_path());
    csv::write_text_atomically(page, reports::comparison_html(comparison));
  } catch (const std::exception& unwritable) {
    std::cerr << fmt::format("dmls-study compare: error: {}\n", unwritable.what());
    return kRunFailed;
  }
  spdlog::info("wrote {}", page.string());
  return kSuccess;
}

}  // namespace dmls::cli
