#pragma once
/// The name a typo most likely meant, for "did you mean ...?" in messages about unknown names.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrtt {

/// The name in `names` closest to `typed` by edit distance (insertions, deletions, substitutions),
/// when it is close enough to be a typo: at most 2 edits, or a third of the name for long ones.
/// The first of equally close names wins; none when nothing is that close.
std::optional<std::string> nearest_name(std::string_view typed, const std::vector<std::string>& names);

/// `; did you mean "<nearest name>"?`, or "" when no name is that close: the end of a message.
std::string did_you_mean(std::string_view typed, const std::vector<std::string>& names);

}  // namespace mrtt
