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

}  // namespace mrtt
