#pragma once
// Errors in an input file, located to file:line:column.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace dmls::config {

struct Location {
  std::string file;
  std::uint32_t line = 0;    ///< 1-based; 0 when the problem concerns the whole file
  std::uint32_t column = 0;  ///< 1-based; 0 when unknown
};

/// One problem in an input: where, which key, what is wrong (and how to fix it, when we know).
struct Diagnostic {
  Location where;
  std::string key;  ///< dotted name as written, may be empty
  std::string message;

  /// "case.toml:12:3: error: laser.pwer: unknown key; did you mean laser.power?" (or
  /// "warning:" for an input that is accepted but likely not what was meant).
  std::string format(const char* severity = "error") const;
  /// "case.toml:12:3: laser.power: ..." without the severity, for a log line whose level says
  /// it ("warning: case.toml:12:3: ...", not "warning: case.toml:12:3: warning: ...").
  std::string located() const;
};

/// Thrown when an input is rejected; carries every problem found, in file order.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  /// A single problem at `where`.
  InputError(Location where, std::string key, std::string message);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace dmls::config
