#pragma once
/// The shipped scenarios (scenarios/*.yaml), compiled in: (file stem, YAML text), sorted by name.

#include <string_view>
#include <utility>
#include <vector>

namespace mrtt::detail {

const std::vector<std::pair<std::string_view, std::string_view>>& builtin_scenarios();

}  // namespace mrtt::detail
