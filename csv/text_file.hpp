#pragma once
// Whole text files: read one, or write one through a temporary file renamed into place so that a
// reader (ParaView, a browser, the next `dmls-study report`) never sees half a file.

#include <filesystem>
#include <string>

namespace dmls::csv {

/// Throws std::runtime_error naming the file when it cannot be read.
std::string read_text(const std::filesystem::path& file);

/// Throws std::runtime_error naming the file when it cannot be written.
void write_text_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace dmls::csv
