#include "mrtt/format/output_file.hpp"

#include <unistd.h>

#include <fstream>
#include <string>
#include <system_error>

#include "mrtt/error.hpp"

namespace mrtt {

void write_output_file(const std::filesystem::path& path, std::string_view contents, bool overwrite) {
  namespace fs = std::filesystem;
  if (!overwrite && fs::exists(path)) throw InvalidInput(path.string(), "file exists (use --force to overwrite)");
  fs::path temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) throw InvalidInput(path.string(), "cannot create file");
    file.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    file.close();
    if (!file) {
      fs::remove(temporary);
      throw InvalidInput(path.string(), "cannot write file");
    }
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove(temporary);
    throw InvalidInput(path.string(), "cannot write file: " + error.message());
  }
}

void prepare_output_directory(const std::filesystem::path& dir, std::initializer_list<std::string_view> names,
                              bool overwrite) {
  if (!overwrite)
    for (const std::string_view name : names)
      if (std::filesystem::exists(dir / name))
        throw InvalidInput((dir / name).string(), "file exists (use --force to overwrite)");
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw InvalidInput(dir.string(), "cannot create directory: " + error.message());
}

}  // namespace mrtt
