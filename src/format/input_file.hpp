#pragma once
/// Reading a user's input file whole, with the reason when it cannot be, and the limits every
/// reader of instance, scenario and comparison files shares. Private to src/format.

#include <filesystem>
#include <string>
#include <string_view>

#include "mrtt/format/input_limits.hpp"

namespace mrtt::detail {

/// The file's contents. IoError for a missing file ("no such file"), a directory ("is a
/// directory") or one that cannot be opened or read (the system's reason); LimitExceeded
/// (Limit::input_bytes) for a file above limits.max_file_bytes, before reading it; InvalidInput
/// for an empty file, which no format accepts and whose parse error would say nothing useful.
std::string read_input_file(const std::filesystem::path& path, const InputLimits& limits = {});

/// The two files of a stored result (a comparison's or the trials'): `dir`/`described_by`, read
/// first because it says what the directory is, then `dir`/`rows`. IoError when `dir` is missing
/// or not a directory; each file as read_input_file reads it.
struct StoredFiles {
  std::filesystem::path described_by, rows;
  std::string described_by_text, rows_text;
};
StoredFiles read_stored_files(const std::filesystem::path& dir, const std::string& described_by,
                              const std::string& rows, const InputLimits& limits);

/// Throws LimitExceeded (Limit::input_bytes) naming `source` when `bytes` is above limits.max_file_bytes.
void check_input_size(double bytes, const std::string& source, const InputLimits& limits);

/// Throws InvalidInput naming `source` when the JSON text nests arrays and objects deeper than
/// max_input_nesting, before a parser builds (and a 20 MB file of brackets needs gigabytes for) the tree.
void check_json_nesting(std::string_view json, const std::string& source);

/// The same for the flow collections ([...] and {...}) of YAML text, naming `source` and the
/// line: yaml-cpp scans a whole flow collection before the parser sees its first node. Brackets
/// inside quoted, plain and block scalars and comments are not nesting.
void check_yaml_flow_nesting(std::string_view yaml, const std::string& source);

/// Throws InvalidInput naming `source` and the line when the text is not UTF-8 (YAML's encoding,
/// and the only one the JSON outputs can carry: a scenario's name is written to them).
void check_utf8(std::string_view text, const std::string& source);

/// What an input nested deeper than max_input_nesting is told.
std::string too_deep();

}  // namespace mrtt::detail
