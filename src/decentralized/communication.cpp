#include "mrtt/decentralized/communication.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "mrtt/error.hpp"
#include "portable_random.hpp"

namespace mrtt {

bool partitioned(std::span<const CommunicationPartition> partitions, int a, int b, int step) {
  const auto group_of = [](const CommunicationPartition& partition, int robot) {
    for (std::size_t g = 0; g < partition.groups.size(); ++g)
      if (std::ranges::find(partition.groups[g], robot) != partition.groups[g].end()) return static_cast<int>(g);
    return -1;
  };
  return std::ranges::any_of(partitions, [&](const CommunicationPartition& partition) {
    if (step < partition.from_step || step >= partition.to_step) return false;
    const int ga = group_of(partition, a), gb = group_of(partition, b);
    return ga >= 0 && gb >= 0 && ga != gb;
  });
}

void for_each_link(const Communication& radio, std::span<const CommunicationPartition> partitions,
                   std::span<const std::optional<Pose>> poses, int step, const std::function<void(int, int)>& visit) {
  const auto heard = [&](int a, int b) {
    return poses[static_cast<std::size_t>(a)] && poses[static_cast<std::size_t>(b)] && !partitioned(partitions, a, b, step);
  };
  if (radio.links) {
    for (const auto& [a, b] : *radio.links)
      if (heard(a, b)) visit(std::min(a, b), std::max(a, b));
    return;
  }
  const int robots = static_cast<int>(poses.size());
  for (int a = 0; a < robots; ++a)
    for (int b = a + 1; b < robots; ++b) {
      if (!heard(a, b)) continue;
      const Pose &pa = *poses[static_cast<std::size_t>(a)], &pb = *poses[static_cast<std::size_t>(b)];
      if (std::hypot(pa.x - pb.x, pa.y - pb.y) <= radio.comm_range) visit(a, b);
    }
}

std::vector<std::array<int, 2>> links_at(const Communication& radio, std::span<const CommunicationPartition> partitions,
                                         std::span<const std::optional<Pose>> poses, int step) {
  std::vector<std::array<int, 2>> links;
  for_each_link(radio, partitions, poses, step, [&](int a, int b) { links.push_back({a, b}); });
  std::ranges::sort(links);
  links.erase(std::unique(links.begin(), links.end()), links.end());
  return links;
}

std::vector<std::vector<int>> neighbours_over(std::span<const std::array<int, 2>> links, int robots) {
  std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(robots));
  for (const auto& [a, b] : links)
    neighbours[static_cast<std::size_t>(a)].push_back(b), neighbours[static_cast<std::size_t>(b)].push_back(a);
  for (std::vector<int>& list : neighbours) {
    std::ranges::sort(list);
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return neighbours;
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
