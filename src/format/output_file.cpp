#include "mrtt/format/output_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <string>
#include <system_error>

#include "mrtt/error.hpp"

namespace mrtt {

namespace {

/// What the failed stream operation just left in errno; errno 0 (a stream that failed without saying why) reads as an I/O error, not "Success".
std::error_code last_error() { return {errno != 0 ? errno : EIO, std::generic_category()}; }

/// What write_output_files refuses: a directory where the file goes, or without `overwrite`
/// anything at all there (symlink_status: a dangling link exists too).
void refuse_to_replace(const std::filesystem::path& path, bool overwrite) {
  const std::filesystem::file_status status = std::filesystem::symlink_status(path);
  if (std::filesystem::is_directory(status))
    throw IoError(path.string(), "is a directory, not a file", std::make_error_code(std::errc::is_a_directory));
  if (!overwrite && std::filesystem::exists(status))
    throw IoError(path.string(), "file exists", std::make_error_code(std::errc::file_exists));
}

}  // namespace

void write_output_files(const std::vector<OutputFile>& files, bool overwrite) {
  namespace fs = std::filesystem;
  for (const OutputFile& file : files) refuse_to_replace(file.path, overwrite);
  std::vector<fs::path> temporaries;
  const auto discard = [&] {
    std::error_code ignored;
    for (const fs::path& temporary : temporaries) fs::remove(temporary, ignored);
  };
  for (const OutputFile& file : files) {
    fs::path temporary = file.path;
    temporary += ".tmp-" + std::to_string(::getpid());
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      const std::error_code error = last_error();
      discard();
      throw IoError(file.path.string(), "cannot create file: " + error.message(), error);
    }
    temporaries.push_back(temporary);
    errno = 0;
    out.write(file.contents.data(), static_cast<std::streamsize>(file.contents.size()));
    out.close();
    if (!out) {
      const std::error_code error = last_error();
      discard();
      throw IoError(file.path.string(), "cannot write file: " + error.message() + " (no output file was changed)", error);
    }
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    std::error_code error;
    fs::rename(temporaries[k], files[k].path, error);
    if (error) {
      temporaries.erase(temporaries.begin(), temporaries.begin() + static_cast<std::ptrdiff_t>(k));
      discard();
      throw IoError(files[k].path.string(), "cannot write file: " + error.message(), error);
    }
  }
}

void write_output_file(const std::filesystem::path& path, std::string_view contents, bool overwrite) {
  write_output_files({{path, contents}}, overwrite);
}

void prepare_output_directory(const std::filesystem::path& dir, const std::vector<std::string>& names,
                              bool overwrite) {
  for (const std::string& name : names) refuse_to_replace(dir / name, overwrite);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw IoError(dir.string(), "cannot create directory: " + error.message(), error);
}

}  // namespace mrtt
