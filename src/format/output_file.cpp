#include "mrtt/format/output_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <string>
#include <system_error>

#include "mrtt/error.hpp"

namespace mrtt {

namespace {

/// What the failed stream operation just left in errno.
std::error_code last_error() { return {errno, std::generic_category()}; }

}  // namespace

void write_output_file(const std::filesystem::path& path, std::string_view contents, bool overwrite) {
  namespace fs = std::filesystem;
  if (!overwrite && fs::exists(path))
    throw IoError(path.string(), "file exists", std::make_error_code(std::errc::file_exists));
  fs::path temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) {
      const std::error_code error = last_error();
      throw IoError(path.string(), "cannot create file: " + error.message(), error);
    }
    file.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    file.close();
    if (!file) {
      const std::error_code error = last_error();
      fs::remove(temporary);
      throw IoError(path.string(), "cannot write file", error);
    }
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove(temporary);
    throw IoError(path.string(), "cannot write file: " + error.message(), error);
  }
}

void prepare_output_directory(const std::filesystem::path& dir, const std::vector<std::string>& names,
                              bool overwrite) {
  if (!overwrite)
    for (const std::string& name : names)
      if (std::filesystem::exists(dir / name))
        throw IoError((dir / name).string(), "file exists", std::make_error_code(std::errc::file_exists));
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw IoError(dir.string(), "cannot create directory: " + error.message(), error);
}

}  // namespace mrtt
