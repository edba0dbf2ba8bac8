#include "mrtt/format/result_json.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace mrtt {

using nlohmann::ordered_json;

namespace {

/// DESIGN.md §6's accounting; the diameter is null for a disconnected graph.
ordered_json network_json(const NetworkReport& n) {
  return {{"rounds", n.rounds},
          {"diameter", n.diameter >= 0 ? ordered_json(n.diameter) : ordered_json()},
          {"broadcasts", n.broadcasts},
          {"deliveries", n.deliveries},
          {"bytes", n.bytes},
          {"evaluations_max", n.evaluations_max},
          {"evaluations_total", n.evaluations_total},
          {"duplicated_robots", n.duplicated_robots},
          {"undecided_robots", n.undecided_robots},
          {"unmatched_robots", n.unmatched_robots}};
}

ordered_json result_json(const Assignment& assignment) {
  ordered_json teams = ordered_json::array();
  for (const TeamAssignment& t : assignment.teams)
    teams.push_back({{"target", t.target}, {"robots", t.robots}, {"actions", t.actions}, {"quality", t.quality}});
  ordered_json root = {{"algorithm", assignment.algorithm},
                       {"team_size", assignment.team_size},
                       {"value", assignment.value},
                       {"seconds", assignment.seconds}};
  if (assignment.relaxed) root["relaxed"] = true;
  if (assignment.proven_optimal) root["proven_optimal"] = *assignment.proven_optimal;
  if (assignment.gap) root["gap"] = *assignment.gap;
  root["assignments"] = std::move(teams);
  root["idle_robots"] = assignment.idle_robots;
  root["uncovered_targets"] = assignment.uncovered_targets;
  if (!assignment.uncovered_reasons.empty()) {  // DESIGN.md §7: {"3": "nothing in reach"}
    ordered_json reasons = ordered_json::object();
    for (const auto& [target, reason] : assignment.uncovered_reasons) reasons[std::to_string(target)] = reason;
    root["uncovered_reasons"] = std::move(reasons);
  }
  if (assignment.network) root["network"] = network_json(*assignment.network);
  const std::optional<Algorithm> algorithm = parse_algorithm(assignment.algorithm);
  if (!assignment.backups.empty() || (algorithm && is_resilient(*algorithm))) {  // DESIGN.md §8
    ordered_json backups = ordered_json::array();
    for (const Backup& b : assignment.backups) backups.push_back({{"target", b.target}, {"robot", b.robot}, {"action", b.action}});
    root["backups"] = std::move(backups);
  }
  if (const std::optional<Robustness>& r = assignment.robustness) {
    root["attacks"] = r->attacks;
    root["robust_value"] = r->robust_value;
    root["attack"] = r->attack;
    root["attack_exact"] = r->attack_exact;
    root["value_no_failure"] = r->value_no_failure;
  }
  if (assignment.quality_table == TableKind::sparse) root["quality_table"] = "sparse";  // absent: dense
  return root;
}

}  // namespace

std::string assignment_to_json(const Assignment& assignment) { return result_json(assignment).dump(1) + "\n"; }

std::string comparison_to_json(const std::vector<AlgorithmRun>& runs) {
  ordered_json list = ordered_json::array();
  for (const AlgorithmRun& run : runs)
    list.push_back(run.result ? result_json(*run.result)
                              : ordered_json{{"algorithm", to_string(run.algorithm)}, {"skipped", run.skipped}});
  return list.dump(1) + "\n";
}

}  // namespace mrtt
