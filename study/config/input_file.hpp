#pragma once
// Reading a file a user names, bounded before anything is parsed.
//
// An input file, a points file or a powder file may name anything: /dev/zero, a FIFO, a file of
// gigabytes, TOML nested tens of thousands deep (which overflows the parser's stack), characters
// the TOML parser cannot read safely. Each is refused here with the limit it broke, before it is
// read whole or parsed, so that no input can exhaust memory, hang or crash the program.

#include <cstdint>
#include <filesystem>
#include <string>

#include "config/diagnostic.hpp"

namespace dmls::config {

/// The largest input (TOML) file read, in bytes: 1 MiB, far above any hand-written input; the
/// environment variable DMLS_MAX_INPUT_BYTES raises it.
inline constexpr std::uintmax_t kMaximumInputBytes = std::uintmax_t{1} << 20;
/// The largest data file (design.points, powder.file) read, in bytes: 1 GiB (a particle CSV of
/// 10 million particles); DMLS_MAX_INPUT_BYTES raises it too.
inline constexpr std::uintmax_t kMaximumDataBytes = std::uintmax_t{1} << 30;
/// The deepest nesting of arrays, inline tables and dotted keys accepted in a TOML input.
inline constexpr int kMaximumNesting = 64;

/// Throws InputError at `where` and `key` (empty: the file itself), naming the file and the
/// limit, unless `file` is a regular file no larger than `limit` bytes (or the
/// DMLS_MAX_INPUT_BYTES override).
void check_bounded(const std::filesystem::path& file, std::uintmax_t limit, const Location& where,
                   const std::string& key = "");

/// The text of `file`, after check_bounded.
std::string read_bounded(const std::filesystem::path& file, std::uintmax_t limit,
                         const Location& where, const std::string& key = "");

/// A digest of the content of `file` (FNV-1a, 16 hex digits) when it is a regular file within
/// kMaximumDataBytes, else "" (whatever reads the file refuses it then, at its key). The loader
/// keeps it with every path key's setting, so that the campaign's fingerprints see an edited file
/// as another input without reading it again for every point.
std::string content_digest(const std::filesystem::path& file);

/// Throws InputError at the line and column where `text` nests arrays, inline tables or dotted
/// keys deeper than kMaximumNesting, or holds a character outside ASCII where TOML allows none
/// (outside strings and comments), which the TOML parser (toml++ 3.3) cannot read safely.
void check_toml_text(const std::string& text, const std::filesystem::path& file);

}  // namespace dmls::config
