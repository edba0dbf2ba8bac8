// The comparison store's reader (the shard files compare-merge reads): any comparison.json and
// results.csv are either a shard that validates, or InvalidInput. The input is comparison.json,
// a line "---", then results.csv.
#include <string_view>

#include "fuzz_target.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/comparison_store.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t separator = input.find("\n---\n");
  if (separator == std::string_view::npos) return 0;
  try {
    const mrtt::StoredComparison shard =
        mrtt::parse_comparison(input.substr(0, separator), "comparison.json", input.substr(separator + 5), "results.csv");
    mrtt::validate(shard.options);  // what the reader accepts, the library accepts
    // Writing it out and reading it back gives the same files.
    const mrtt::ComparisonFiles files = mrtt::comparison_files(shard);
    const mrtt::StoredComparison again = mrtt::parse_comparison(files.options_json, "again.json", files.results_csv, "again.csv");
    const mrtt::ComparisonFiles written_again = mrtt::comparison_files(again);
    mrtt::fuzz::require(written_again.options_json == files.options_json && written_again.results_csv == files.results_csv,
                        "the comparison store does not round-trip");
    // Alone, a shard merges when it is the whole comparison, and is reported missing others otherwise.
    try {
      const mrtt::StoredComparison merged = mrtt::merge_comparisons({shard});
      mrtt::fuzz::require(shard.options.shard.count == 1 && merged.rows.size() == shard.rows.size(),
                          "a lone shard merged although others are missing");
    } catch (const mrtt::InvalidInput&) {
      mrtt::fuzz::require(shard.options.shard.count > 1, "the whole comparison did not merge");
    }
  } catch (const mrtt::InvalidInput&) {
  }
  return 0;
}
