// The trials store's reader (the shard files simulate-merge reads): any trials.json and trials.csv
// are either a shard that validates, or InvalidInput. The input is trials.json, a line "---",
// then trials.csv.
#include <string_view>

#include "fuzz_target.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/trials_store.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t separator = input.find("\n---\n");
  if (separator == std::string_view::npos) return 0;
  try {
    const mrtt::StoredTrials shard = mrtt::parse_trials(input.substr(0, separator), "trials.json", input.substr(separator + 5), "trials.csv");
    mrtt::validate(shard.options);  // what the reader accepts, the library accepts
    // Writing it out and reading it back gives the same files.
    const mrtt::TrialsFiles files = mrtt::trials_files(shard);
    const mrtt::StoredTrials again = mrtt::parse_trials(files.options_json, "again.json", files.trials_csv, "again.csv");
    const mrtt::TrialsFiles written_again = mrtt::trials_files(again);
    mrtt::fuzz::require(written_again.options_json == files.options_json && written_again.trials_csv == files.trials_csv,
                        "the trials store does not round-trip");
    // Alone, a shard merges when it is the whole run, and is reported missing others otherwise.
    try {
      const mrtt::StoredTrials merged = mrtt::merge_trials({shard});
      mrtt::fuzz::require(shard.options.shard.count == 1 && merged.rows == shard.rows, "a lone shard merged although others are missing");
    } catch (const mrtt::InvalidInput&) {
      mrtt::fuzz::require(shard.options.shard.count > 1, "the whole run did not merge");
    }
  } catch (const mrtt::InvalidInput&) {
  }
  return 0;
}
