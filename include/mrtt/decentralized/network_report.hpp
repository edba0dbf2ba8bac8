#pragma once
/// What a decentralized assignment cost the radio (DESIGN.md §6 "Accounting"), reported beside
/// the assignment it produced.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace mrtt {

/// The radio's accounting: the numbers a comparison keeps of every decentralized run.
struct NetworkCost {
  int rounds = 0;                       ///< until the last robot decided
  int diameter = -1;                    ///< of the communication graph; -1 when it is disconnected
  std::int64_t broadcasts = 0;
  std::int64_t deliveries = 0;          ///< (sender, receiver) pairs that arrived
  std::int64_t bytes = 0;               ///< sent, in the documented binary encoding
  std::int64_t evaluations_max = 0;     ///< quality evaluations of the busiest robot
  std::int64_t evaluations_total = 0;
};

/// The accounting, and the robots whose decisions formed no team of the assignment.
struct NetworkReport : NetworkCost {
  std::vector<int> duplicated_robots{};  ///< in a team whose target a better team also claimed
  std::vector<int> undecided_robots{};   ///< still undecided at max_rounds: idle policy
  std::vector<int> unmatched_robots{};   ///< committed to a team another member did not commit to: idle
};

/// Adds `more`'s accounting, of other rounds or robots, to `into`'s: rounds add when `more`'s
/// followed `into`'s, and take the larger when they ran at once (disjoint robots); the busiest
/// robot's evaluations add (a bound), the robot lists merge. The diameter stays `into`'s.
inline void add_report(NetworkReport& into, const NetworkReport& more, bool sequential) {
  into.rounds = sequential ? into.rounds + more.rounds : std::max(into.rounds, more.rounds);
  into.broadcasts += more.broadcasts;
  into.deliveries += more.deliveries;
  into.bytes += more.bytes;
  into.evaluations_max = sequential ? into.evaluations_max + more.evaluations_max : std::max(into.evaluations_max, more.evaluations_max);
  into.evaluations_total += more.evaluations_total;
  for (auto [list, extra] : {std::pair{&into.duplicated_robots, &more.duplicated_robots},
                             {&into.undecided_robots, &more.undecided_robots},
                             {&into.unmatched_robots, &more.unmatched_robots}}) {
    list->insert(list->end(), extra->begin(), extra->end());
    std::ranges::sort(*list);
  }
}

}  // namespace mrtt
