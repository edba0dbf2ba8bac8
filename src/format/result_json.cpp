#include "mrtt/format/result_json.hpp"

#include <nlohmann/json.hpp>
#include <string>

#include "enum_names.hpp"

namespace mrtt {

using nlohmann::ordered_json;

namespace {

constexpr detail::EnumNames<UncoveredReason, 1> uncovered_reason_names{{{UncoveredReason::nothing_in_reach, "nothing in reach"}}};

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

ordered_json result_json(const SolveResult& result) {
  const Assignment& assignment = result.assignment;
  ordered_json teams = ordered_json::array();
  for (const TeamAssignment& t : assignment.teams)
    teams.push_back({{"target", t.target}, {"robots", t.robots}, {"actions", t.actions}, {"quality", t.quality}});
  ordered_json root = {{"algorithm", to_string(assignment.algorithm)},
                       {"team_size", assignment.team_size},
                       {"value", assignment.value},
                       {"seconds", assignment.seconds}};
  if (assignment.status == AssignmentStatus::upper_bound) root["relaxed"] = true;
  if (assignment.from_exact_solver()) {
    root["proven_optimal"] = assignment.status == AssignmentStatus::proven_optimal;
    root["gap"] = assignment.gap;
  }
  root["assignments"] = std::move(teams);
  root["idle_robots"] = assignment.idle_robots;
  root["uncovered_targets"] = assignment.uncovered_targets;
  if (!assignment.uncovered_reasons.empty()) {  // DESIGN.md §7: {"3": "nothing in reach"}
    ordered_json reasons = ordered_json::object();
    for (const auto& [target, reason] : assignment.uncovered_reasons) reasons[std::to_string(target)] = to_string(reason);
    root["uncovered_reasons"] = std::move(reasons);
  }
  if (result.network) root["network"] = network_json(*result.network);
  if (!result.backups.empty() || is_resilient(assignment.algorithm)) {  // DESIGN.md §8
    ordered_json backups = ordered_json::array();
    for (const Backup& b : result.backups) backups.push_back({{"target", b.target}, {"robot", b.robot}, {"action", b.action}});
    root["backups"] = std::move(backups);
  }
  if (const std::optional<Robustness>& r = result.robustness) {
    root["attacks"] = r->attacks;
    root["robust_value"] = r->robust_value;
    root["attack"] = r->attack;
    root["attack_exact"] = r->attack_exact;
    root["value_no_failure"] = r->value_no_failure;
  }
  if (assignment.table_kind == TableKind::sparse) root["quality_table"] = "sparse";  // absent: dense
  return root;
}

}  // namespace

std::string_view to_string(UncoveredReason reason) { return detail::name_of(uncovered_reason_names, reason); }

std::string result_to_json(const SolveResult& result) { return result_json(result).dump(1) + "\n"; }

std::string results_to_json(const std::vector<AlgorithmRun>& runs) {
  ordered_json list = ordered_json::array();
  for (const AlgorithmRun& run : runs)
    list.push_back(run.result ? result_json(*run.result)
                              : ordered_json{{"algorithm", to_string(run.algorithm)}, {"skipped", run.skipped}});
  return list.dump(1) + "\n";
}

}  // namespace mrtt
