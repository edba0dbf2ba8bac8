#pragma once
/// The replay page's template, style sheet and script (src/report/assets/), compiled in:
/// (file name, contents).

#include <string_view>
#include <utility>
#include <vector>

namespace mrtt::detail {

const std::vector<std::pair<std::string_view, std::string_view>>& replay_assets();

}  // namespace mrtt::detail
