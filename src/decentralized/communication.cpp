#include "mrtt/decentralized/communication.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "mrtt/error.hpp"
#include "portable_random.hpp"

namespace mrtt {

bool in_radio_range(const Communication& communication, int a, const Pose& pa, int b, const Pose& pb) {
  if (communication.links)
    return std::ranges::any_of(*communication.links, [&](const std::array<int, 2>& link) {
      return (link[0] == a && link[1] == b) || (link[0] == b && link[1] == a);
    });
  return std::hypot(pa.x - pb.x, pa.y - pb.y) <= communication.comm_range;
}

bool delivery_lost(const Communication& communication, RadioTraffic traffic, std::uint64_t step, int round, int sender,
                   int receiver) {
  if (!(communication.drop_probability > 0.0)) return false;
  const std::uint64_t seed = communication.seed, r = static_cast<std::uint64_t>(round),
                      from = static_cast<std::uint64_t>(sender), to = static_cast<std::uint64_t>(receiver);
  constexpr std::uint64_t measurement_stream = 0x6d656173;  // "meas": a sixth key part
  const double draw = traffic == RadioTraffic::planning ? detail::keyed_unit({seed, step, r, from, to})
                                                        : detail::keyed_unit({seed, step, r, from, to, measurement_stream});
  return draw < communication.drop_probability;
}

void check_hop_or_round_limit(std::optional<int> limit, const std::string& where) {
  if (limit && *limit < 1) throw InvalidInput(where, "must be >= 1, got " + std::to_string(*limit));
}

void validate(const Communication& communication, int robots) {
  if (!(communication.comm_range >= 0.0))
    throw InvalidInput("communication.comm_range", std::to_string(communication.comm_range) + " is not ≥ 0 (or inf)");
  if (!(communication.drop_probability >= 0.0 && communication.drop_probability <= 1.0))
    throw InvalidInput("communication.drop_probability", std::to_string(communication.drop_probability) + " is not in [0, 1]");
  check_hop_or_round_limit(communication.hops, "communication.hops");
  check_hop_or_round_limit(communication.max_rounds, "communication.max_rounds");
  if (!communication.links) return;
  for (std::size_t k = 0; k < communication.links->size(); ++k) {
    const std::string where = "communication.links[" + std::to_string(k) + "]";
    const auto [a, b] = (*communication.links)[k];
    for (int robot : {a, b})
      if (robot < 0 || robot >= robots)
        throw InvalidInput(where, "robot " + std::to_string(robot) + " is not in [0, " + std::to_string(robots) + ")");
    if (a == b) throw InvalidInput(where, "links robot " + std::to_string(a) + " to itself");
  }
}

}  // namespace mrtt
