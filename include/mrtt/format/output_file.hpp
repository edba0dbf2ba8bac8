#pragma once
/// Writing result files without ever leaving a half-written file or clobbering a user's file.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mrtt {

/// One file to write: where, and its whole text.
struct OutputFile {
  std::filesystem::path path;
  std::string_view contents;
};

/// Writes each file to a temporary beside it, then, once all are complete, renames them into
/// place: a full disk or a failed write leaves none of them changed. Refuses, before writing
/// anything, to replace an existing file (a symbolic link counts, even a dangling one) unless
/// `overwrite` (IoError, code std::errc::file_exists), and a directory in any case
/// (std::errc::is_a_directory). Any other failure is an IoError naming the file and the reason.
void write_output_files(const std::vector<OutputFile>& files, bool overwrite);

/// write_output_files for one file.
void write_output_file(const std::filesystem::path& path, std::string_view contents, bool overwrite);

/// Readies `dir` for a command's files `names`: refuses as write_output_files does when one
/// exists (and not `overwrite`) or is a directory, then creates the directory when missing. Called before any of them is
/// written, so a refused command leaves nothing behind.
void prepare_output_directory(const std::filesystem::path& dir, const std::vector<std::string>& names,
                              bool overwrite);

}  // namespace mrtt
