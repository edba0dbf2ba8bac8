#pragma once
/// Writing result files without ever leaving a half-written file or clobbering a user's file.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mrtt {

/// Writes `contents` to a temporary file beside `path`, then renames it into place. Refuses
/// (IoError, code std::errc::file_exists) to replace an existing file unless `overwrite`; any
/// other failure is an IoError too.
void write_output_file(const std::filesystem::path& path, std::string_view contents, bool overwrite);

/// Readies `dir` for a command's files `names`: refuses (IoError, file_exists) when one exists
/// and not `overwrite`, then creates the directory when missing. Called before any of them is
/// written, so a refused command leaves nothing behind.
void prepare_output_directory(const std::filesystem::path& dir, const std::vector<std::string>& names,
                              bool overwrite);

}  // namespace mrtt
