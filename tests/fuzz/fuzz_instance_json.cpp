// The instance JSON reader: any input is either an instance that validates, or InvalidInput.
#include <string_view>

#include "fuzz_target.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/instance_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const mrtt::Instance instance = mrtt::parse_instance_file(text, "fuzz.json").instance;
    mrtt::validate(instance);  // what the reader accepts, the library accepts
    // Writing it out and reading it back gives the same instance.
    const std::string written = mrtt::instance_to_json(instance);
    mrtt::fuzz::require(mrtt::instance_to_json(mrtt::parse_instance_file(written, "again.json").instance) == written,
                        "instance JSON does not round-trip");
  } catch (const mrtt::InvalidInput&) {
  }
  return 0;
}
