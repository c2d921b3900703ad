#include "config/input_file.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>

namespace dmls::config {

namespace {

std::uintmax_t effective_limit(std::uintmax_t limit) {
  if (const char* override_text = std::getenv("DMLS_MAX_INPUT_BYTES")) {
    char* end = nullptr;
    const unsigned long long value = std::strtoull(override_text, &end, 10);
    if (end != override_text && *end == '\0' && value > 0) return value;
  }
  return limit;
}

}  // namespace

void check_bounded(const std::filesystem::path& file, std::uintmax_t limit, const Location& where,
                   const std::string& key) {
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  // At the file itself the location names it already; at a key the message must.
  const std::string named = key.empty() ? std::string() : file.string() + ": ";
  if (error || !std::filesystem::exists(status)) {
    throw InputError(where, key, named + "cannot read the file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError(
        where, key,
        fmt::format("{} is not a regular file (a directory, device or pipe)", file.string()));
  }
  const std::uintmax_t bytes = std::filesystem::file_size(file, error);
  const std::uintmax_t allowed = effective_limit(limit);
  if (error || bytes > allowed) {
    throw InputError(where, key,
                     fmt::format("{} holds {} bytes, more than the {} an input may hold (set "
                                 "DMLS_MAX_INPUT_BYTES to allow more)",
                                 file.string(), bytes, allowed));
  }
}

std::string read_bounded(const std::filesystem::path& file, std::uintmax_t limit,
                         const Location& where, const std::string& key) {
  check_bounded(file, limit, where, key);
  std::ifstream stream(file, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  if (!stream) throw InputError(where, key, file.string() + ": cannot read the file");
  return text.str();
}

std::string content_digest(const std::filesystem::path& file) {
  std::string text;
  try {
    text = read_bounded(file, kMaximumDataBytes, {});
  } catch (const InputError&) {
    return "";
  }
  std::uint64_t hash = 1469598103934665603ULL;
  for (const unsigned char ch : text) hash = (hash ^ ch) * 1099511628211ULL;
  return fmt::format("{:016x}", hash);
}

void check_toml_text(const std::string& text, const std::filesystem::path& file) {
  std::uint32_t line = 1, column = 1;  // of text[i]
  std::size_t i = 0;
  char before = '\n';      // text[i - 1], or a newline at the start
  const auto next = [&] {  // moves past text[i]
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    before = text[i++];
  };
  const auto refuse = [&](const std::string& message) {
    throw InputError({file.string(), line, column}, "", message);
  };
  int depth = 0, dots = 0;
  const auto too_deep = [&](int level) {
    if (level <= kMaximumNesting) return;
    refuse(fmt::format(
        "nested more than {} levels deep (arrays, inline tables or dotted keys): no input needs "
        "that",
        kMaximumNesting));
  };
  const auto is_ascii = [](char c) { return static_cast<unsigned char>(c) < 0x80; };
  // A backslash at text[i] in a multi-line basic string that ends its line ("\" then spaces or
  // tabs up to the newline): the parser then skips every space and newline after it.
  const auto ends_line = [&] {
    std::size_t k = i + 1;
    while (k < text.size() && (text[k] == ' ' || text[k] == '\t')) ++k;
    return k < text.size() &&
           (text[k] == '\n' || (text[k] == '\r' && k + 1 < text.size() && text[k + 1] == '\n'));
  };
  // toml++ 3.3 asks whether a character outside ASCII is whitespace where TOML allows only ASCII
  // (outside strings and comments, and after a line-ending backslash in a multi-line string), and
  // for most such characters (U+00A1 to U+0499, U+2D6E to U+3167, U+FB06 to U+FEFE) that
  // question is undefined behaviour (marzer/tomlplusplus#190, #295): the text is refused first.
  const std::string outside_ascii =
      "a character outside ASCII outside a string or comment: TOML keys and values are ASCII "
      "there (a key that is not can be written in quotes)";
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) i = 3;  // a UTF-8 byte order mark
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      dots = 0;
    } else if (c == '#') {  // a comment runs to the end of the line
      while (i < text.size() && text[i] != '\n') next();
      continue;
    } else if ((c == '"' || c == '\'') &&
               std::string_view(" \t\n=[{,").find(before) != std::string_view::npos) {
      // A string: skip to its end, multi-line ones included. A quote that follows anything else
      // (1.5"x", a"b") is part of a bare word the parser reads on, or refuses, there.
      const std::size_t width = text.compare(i, 3, std::string(3, c)) == 0 ? 3 : 1;
      const std::string close(width, c);
      for (std::size_t k = 0; k < width; ++k) next();
      while (i < text.size() && text.compare(i, width, close) != 0) {
        if (c == '"' && text[i] == '\\' && width == 3 && ends_line()) {
          next();
          while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) next();
          if (i < text.size() && !is_ascii(text[i])) {
            refuse(
                "a character outside ASCII first after a line-ending backslash in a multi-line "
                "string: the TOML parser cannot read it there; keep it on the backslash's line or "
                "write it as an escape (\\u00e9)");
          }
          continue;
        }
        if (c == '"' && text[i] == '\\' && i + 1 < text.size()) next();  // an escaped character
        next();
      }
      // A multi-line string may end in one or two quotes of its own before its closing three
      // ("""a""""): skipping every quote there leaves the parser nothing this scan did not see.
      if (width == 3) {
        while (i + width < text.size() && text[i + width] == c) next();
      }
      for (std::size_t k = 0; k < width && i < text.size(); ++k) next();
      continue;
    } else if (!is_ascii(c)) {
      refuse(outside_ascii);
    } else if (c == '[' || c == '{') {
      too_deep(++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == '.') {  // the dots of one key, spaces around them included ("a . b = 1")
      too_deep(++dots);
    }
    // A key ends at '=', and a value (which holds one dot at most: 1.5, a time) at ',' or a
    // bracket.
    if (c == ',' || c == '=' || c == '[' || c == ']' || c == '{' || c == '}') dots = 0;
    next();
  }
}

}  // namespace dmls::config
