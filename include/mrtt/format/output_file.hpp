#pragma once
/// Writing result files without ever leaving a half-written file or clobbering a user's file.

#include <filesystem>
#include <string_view>

namespace mrtt {

/// Writes `contents` to a temporary file beside `path`, then renames it into place. Refuses
/// (InvalidInput) to replace an existing file unless `overwrite`.
void write_output_file(const std::filesystem::path& path, std::string_view contents, bool overwrite);

}  // namespace mrtt
