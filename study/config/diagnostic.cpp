#include "diagnostic.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>

namespace dmls::config {

namespace {

std::string place_of(const Location& where) {
  std::string place = where.file;
  if (where.line > 0) place += fmt::format(":{}", where.line);
  if (where.line > 0 && where.column > 0) place += fmt::format(":{}", where.column);
  return place;
}

}  // namespace

std::string Diagnostic::format(const char* severity) const {
  const std::string place = place_of(where);
  if (key.empty()) return fmt::format("{}: {}: {}", place, severity, message);
  return fmt::format("{}: {}: {}: {}", place, severity, key, message);
}

std::string Diagnostic::located() const {
  const std::string place = place_of(where);
  if (key.empty()) return fmt::format("{}: {}", place, message);
  return fmt::format("{}: {}: {}", place, key, message);
}

namespace {
std::string join_messages(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& diagnostic : diagnostics) {
    if (!text.empty()) text += '\n';
    text += diagnostic.format();
  }
  return text;
}

std::vector<Diagnostic> in_file_order(std::vector<Diagnostic> diagnostics) {
  std::stable_sort(
      diagnostics.begin(), diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return std::tie(a.where.line, a.where.column) < std::tie(b.where.line, b.where.column);
      });
  return diagnostics;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_messages(in_file_order(diagnostics))),
      diagnostics_(in_file_order(std::move(diagnostics))) {}

namespace {
std::vector<Diagnostic> single(Location where, std::string key, std::string message) {
  std::vector<Diagnostic> diagnostics(1);
  diagnostics[0].where = std::move(where);
  diagnostics[0].key = std::move(key);
  diagnostics[0].message = std::move(message);
  return diagnostics;
}
}  // namespace

InputError::InputError(Location where, std::string key, std::string message)
    : InputError(single(std::move(where), std::move(key), std::move(message))) {}

}  // namespace dmls::config
