#include "format/input_file.hpp"

#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include "mrtt/error.hpp"

namespace mrtt::detail {

std::string read_input_file(const std::filesystem::path& path) {
  std::error_code status;
  if (!std::filesystem::exists(path, status))
    throw IoError(path.string(), "no such file", std::make_error_code(std::errc::no_such_file_or_directory));
  if (std::filesystem::is_directory(path, status))
    throw IoError(path.string(), "is a directory, not a file", std::make_error_code(std::errc::is_a_directory));
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    const std::error_code reason(errno, std::generic_category());
    throw IoError(path.string(), "cannot open file: " + reason.message(), reason);
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) {
    const std::error_code reason(errno, std::generic_category());
    throw IoError(path.string(), "cannot read file: " + reason.message(), reason);
  }
  if (text.str().find_first_not_of(" \t\r\n") == std::string::npos) throw InvalidInput(path.string(), "empty file");
  return text.str();
}

}  // namespace mrtt::detail
