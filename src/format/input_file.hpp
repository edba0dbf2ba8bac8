#pragma once
/// Reading a user's input file whole, with the reason when it cannot be: what every reader of
/// instance, scenario and comparison files shares. Private to src/format.

#include <filesystem>
#include <string>

namespace mrtt::detail {

/// The file's contents. IoError for a missing file ("no such file"), a directory ("is a
/// directory") or one that cannot be opened or read (the system's reason); InvalidInput for an
/// empty file, which no format accepts and whose parse error would say nothing useful.
std::string read_input_file(const std::filesystem::path& path);

}  // namespace mrtt::detail
