#include "format/input_file.hpp"

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <system_error>

#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"

namespace mrtt::detail {

std::string read_input_file(const std::filesystem::path& path, const InputLimits& limits) {
  std::error_code status;
  if (!std::filesystem::exists(path, status))
    throw IoError(path.string(), "no such file", std::make_error_code(std::errc::no_such_file_or_directory));
  if (std::filesystem::is_directory(path, status))
    throw IoError(path.string(), "is a directory, not a file", std::make_error_code(std::errc::is_a_directory));
  if (const std::uintmax_t size = std::filesystem::file_size(path, status); !status)  // a pipe has none: read_bounded checks it
    check_input_size(static_cast<double>(size), path.string(), limits);
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    const std::error_code reason(errno, std::generic_category());
    throw IoError(path.string(), "cannot open file: " + reason.message(), reason);
  }
  std::string contents = read_bounded(file, path.string(), limits);  // a file may grow, or be a device
  if (file.bad()) {
    const std::error_code reason(errno, std::generic_category());
    throw IoError(path.string(), "cannot read file: " + reason.message(), reason);
  }
  if (contents.find_first_not_of(" \t\r\n") == std::string::npos) throw InvalidInput(path.string(), "empty file");
  return contents;
}

void check_input_size(double bytes, const std::string& source, const InputLimits& limits) {
  if (bytes <= static_cast<double>(limits.max_file_bytes)) return;
  throw LimitExceeded(Limit::input_bytes, bytes, static_cast<double>(limits.max_file_bytes),
                      source + ": " + format_bytes(static_cast<std::size_t>(bytes)) +
                          ", above the limit of " + format_bytes(limits.max_file_bytes) + " for an input file");
}

void check_utf8(std::string_view text, const std::string& source) {
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    // Continuation bytes and, per lead byte, the smallest second byte allowed (no overlong forms,
    // no surrogates, nothing above U+10FFFF).
    const int length = lead < 0x80 ? 1 : lead >= 0xC2 && lead <= 0xDF ? 2 : lead >= 0xE0 && lead <= 0xEF ? 3
                                                           : lead >= 0xF0 && lead <= 0xF4 ? 4 : 0;
    const unsigned char low = lead == 0xE0 ? 0xA0 : lead == 0xF0 ? 0x90 : 0x80;
    const unsigned char high = lead == 0xED ? 0x9F : lead == 0xF4 ? 0x8F : 0xBF;
    bool valid = length > 0 && i + static_cast<std::size_t>(length) <= text.size();
    for (int k = 1; valid && k < length; ++k) {
      const unsigned char c = byte(i + static_cast<std::size_t>(k));
      valid = k == 1 ? c >= low && c <= high : c >= 0x80 && c <= 0xBF;
    }
    if (!valid) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", lead);
      throw InvalidInput(source + ":" + std::to_string(line), std::string("not UTF-8 text (byte ") + hex + ")");
    }
    if (lead == '\n') ++line;
    i += static_cast<std::size_t>(length);
  }
}

std::string too_deep() {
  return "nested more than " + std::to_string(max_input_nesting) + " levels deep, deeper than any field of the format";
}

void check_json_nesting(std::string_view json, const std::string& source) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      if (c == '\\') ++i;  // the escaped character cannot end the string
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_input_nesting) throw InvalidInput(source, too_deep());
    } else if (c == ']' || c == '}') {
      --depth;  // unbalanced text is the parser's to report
    }
  }
}

}  // namespace mrtt::detail

namespace mrtt {

std::string read_bounded(std::istream& in, const std::string& source, const InputLimits& limits) {
  // At most one chunk past the limit, then refused: what has no end is never held whole.
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= limits.max_file_bytes && in.read(chunk, sizeof chunk).gcount() > 0)
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  detail::check_input_size(static_cast<double>(text.size()), source, limits);
  return text;
}

}  // namespace mrtt

namespace mrtt::detail {

void check_yaml_flow_nesting(std::string_view yaml, const std::string& source) {
  int depth = 0, line = 1;
  bool node_start = true;  // where a flow collection, a quoted scalar or a block scalar may begin
  const auto blank = [&](std::size_t i) { return i >= yaml.size() || yaml[i] == ' ' || yaml[i] == '\t' || yaml[i] == '\n' || yaml[i] == '\r'; };
  const auto skip_line = [&](std::size_t& i) {
    while (i < yaml.size() && yaml[i] != '\n') ++i;
    --i;  // the newline itself is seen next
  };
  for (std::size_t i = 0; i < yaml.size(); ++i) {
    const char c = yaml[i];
    if (c == '\n') {
      ++line;
      if (depth == 0) node_start = true;
    } else if (c == ' ' || c == '\t' || c == '\r') {
    } else if (c == '#' && (i == 0 || blank(i - 1))) {
      skip_line(i);
    } else if (node_start && (c == '"' || c == '\'')) {
      for (++i; i < yaml.size() && yaml[i] != c; ++i) {  // '' inside '...' closes and reopens: the same
        if (yaml[i] == '\n') ++line;
        if (c == '"' && yaml[i] == '\\') ++i;
      }
      node_start = false;
    } else if (node_start && (c == '&' || c == '!')) {  // an anchor or a tag: the node follows it
      while (!blank(i + 1)) ++i;
    } else if (node_start && (c == '[' || c == '{')) {
      if (++depth > max_input_nesting) throw InvalidInput(source + ":" + std::to_string(line), too_deep());
    } else if (node_start && depth == 0 && (c == '|' || c == '>')) {  // a block scalar: its lines are text
      std::size_t indent = 0;
      for (std::size_t k = yaml.rfind('\n', i) == std::string_view::npos ? 0 : yaml.rfind('\n', i) + 1; yaml[k] == ' '; ++k) ++indent;
      skip_line(i);
      for (std::size_t next = i + 2; next < yaml.size(); next = i + 2) {  // i + 1 is the newline
        std::size_t k = next;
        while (k < yaml.size() && yaml[k] == ' ') ++k;
        if (k < yaml.size() && yaml[k] != '\n' && k - next <= indent) break;
        ++line, i = k, skip_line(i);
      }
    } else if (depth > 0 && (c == ']' || c == '}')) {
      --depth, node_start = false;
    } else if (depth > 0 && c == ',') {
      node_start = true;
    } else if (((c == '-' || c == '?' || c == ':') && blank(i + 1)) || (depth > 0 && c == ':')) {  // JSON: "a":[...]
      node_start = true;
    } else {
      node_start = false;
    }
  }
}

StoredFiles read_stored_files(const std::filesystem::path& dir, const std::string& described_by,
                              const std::string& rows, const InputLimits& limits) {
  if (!std::filesystem::exists(dir))
    throw IoError(dir.string(), "no such directory", std::make_error_code(std::errc::no_such_file_or_directory));
  if (!std::filesystem::is_directory(dir))
    throw IoError(dir.string(), "not a directory", std::make_error_code(std::errc::not_a_directory));
  StoredFiles files{dir / described_by, dir / rows, {}, {}};
  files.described_by_text = read_input_file(files.described_by, limits);
  files.rows_text = read_input_file(files.rows, limits);
  return files;
}

}  // namespace mrtt::detail
