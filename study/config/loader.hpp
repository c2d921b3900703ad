#pragma once
// Reading an input file into a Config, strictly.
//
// Every key is checked against the schema: unknown keys (with the nearest known name suggested),
// wrong types, units of the wrong dimension, values out of range, missing required keys and TOML
// syntax errors are all reported with file:line:column, together, in one InputError. Nothing is
// accepted silently: no value is clamped and no unknown key is ignored. The schema is the
// caller's: the study's (campaign::study_schema) offers the names of the layers above config/.

#include <filesystem>
#include <string>
#include <string_view>

#include "config.hpp"
#include "schema.hpp"

namespace dmls::config {

/// Reads and validates `file`: a regular file within the size and nesting limits
/// (input_file.hpp) that sets something (an empty or comment-only file is refused). Throws
/// InputError.
Config load_input(const std::filesystem::path& file, const Schema& schema);

/// What load_input does with the text once it has read `file` within the size limit: the
/// nesting limit, the refusal of a file that sets nothing, then parse_input. Throws InputError.
Config load_input_text(const std::string& text, const std::filesystem::path& file,
                       const Schema& schema);

/// Validates TOML text as if read from a file named `file_name` (relative paths in it are taken
/// relative to that file's folder). Throws InputError.
Config parse_input(std::string_view text, const std::filesystem::path& file_name,
                   const Schema& schema);

}  // namespace dmls::config
