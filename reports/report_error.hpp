#pragma once
// The error of every reader of an output directory: the directory is not one, or a file the
// reader needs is missing or malformed. Its own header, so that the readers (and the campaign
// code that reads the analysis files) need not include the report facade (report.hpp).

#include <stdexcept>

namespace dmls::reports {

/// The directory is not an output directory, or lacks a file the report needs.
class ReportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dmls::reports
