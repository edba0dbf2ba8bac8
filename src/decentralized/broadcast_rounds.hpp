#pragma once
/// The synchronous rounds of the simulated radio (DESIGN.md §6), the one loop of the simulated
/// network's planners and of the closed loop's measurement exchange: each round every robot's
/// outbox, then every receiver takes its neighbours' broadcasts, senders increasing, except those
/// delivery_lost drops. Each receiver touches only its own state, so the receptions of a round
/// may run in parallel and the result does not depend on the thread count.

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <stop_token>
#include <vector>

#include "mrtt/decentralized/communication.hpp"
#include "parallel.hpp"
#include "stop_request.hpp"

namespace mrtt::detail {

/// What the rounds cost the radio.
struct RoundAccount {
  int rounds = 0;  ///< rounds whose broadcasts went out
  std::int64_t broadcasts = 0;
  std::int64_t deliveries = 0;  ///< (sender, receiver) pairs that arrived
  std::int64_t bytes = 0;
  std::vector<std::array<int, 2>> dropped_links{};  ///< lower robot first, increasing, each once
};

/// A robot's broadcast of a round, and its size on the air.
template <class Payload>
struct Broadcast {
  Payload payload;
  std::int64_t bytes = 0;
};

struct RoundSettings {
  RadioTraffic traffic = RadioTraffic::planning;  ///< the drop stream
  std::uint64_t step = 0;                         ///< part of the drop stream's key
  std::optional<int> last_round{};                ///< none: until finished() says so
  /// Links cut by round (a partition's from_step and to_step count rounds here): what such a
  /// link would carry is neither delivered nor counted as dropped.
  std::span<const CommunicationPartition> partitions{};
  int threads = 1;
  std::stop_token stop{};  ///< once requested, the next round throws Stopped
};

/// Runs rounds 1, 2, ... over `neighbours` (each list increasing): outbox(i) gives robot i's
/// std::optional<Broadcast<Payload>> of the round; once every robot's is taken, finished(any sent)
/// may end the rounds before that round's broadcasts go out; otherwise receive(receiver, payload)
/// delivers them. Ends after `last_round` at the latest.
template <class Payload, class Outbox, class Receive, class Finished>
RoundAccount run_rounds(const Communication& radio, const std::vector<std::vector<int>>& neighbours,
                        const RoundSettings& settings, Outbox&& outbox, Receive&& receive, Finished&& finished) {
  const std::size_t N = neighbours.size();
  RoundAccount account;
  std::vector<std::optional<Broadcast<Payload>>> sent(N);
  std::vector<std::int64_t> delivered(N);
  std::vector<std::vector<int>> dropped_from(N);  // per receiver, its senders lost
  for (int round = 1; !settings.last_round || round <= *settings.last_round; ++round) {
    throw_if_stopped(settings.stop);
    parallel_for(N, settings.threads, 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) sent[i] = outbox(i);
    });
    if (finished(std::ranges::any_of(sent, [](const auto& broadcast) { return broadcast.has_value(); }))) break;
    account.rounds = round;
    parallel_for(N, settings.threads, 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t receiver = begin; receiver < end; ++receiver) {
        delivered[receiver] = 0;
        for (const int sender : neighbours[receiver]) {
          const std::optional<Broadcast<Payload>>& broadcast = sent[static_cast<std::size_t>(sender)];
          if (!broadcast || partitioned(settings.partitions, sender, static_cast<int>(receiver), round)) continue;
          if (delivery_lost(radio, settings.traffic, settings.step, round, sender, static_cast<int>(receiver))) {
            dropped_from[receiver].push_back(sender);
            continue;
          }
          receive(receiver, broadcast->payload);
          ++delivered[receiver];
        }
      }
    });
    for (std::size_t i = 0; i < N; ++i) {
      account.broadcasts += sent[i].has_value();
      account.bytes += sent[i] ? sent[i]->bytes : 0;
      account.deliveries += delivered[i];
    }
  }
  for (std::size_t receiver = 0; receiver < N; ++receiver)
    for (const int sender : dropped_from[receiver])
      account.dropped_links.push_back({std::min(sender, static_cast<int>(receiver)), std::max(sender, static_cast<int>(receiver))});
  std::ranges::sort(account.dropped_links);
  account.dropped_links.erase(std::unique(account.dropped_links.begin(), account.dropped_links.end()), account.dropped_links.end());
  return account;
}

}  // namespace mrtt::detail
