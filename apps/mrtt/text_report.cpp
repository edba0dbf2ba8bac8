#include "text_report.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "mrtt/format/result_json.hpp"

namespace mrtt::cli {

namespace {

std::string joined(const std::vector<int>& values) {
  if (values.empty()) return "none";
  std::ostringstream out;
  for (std::size_t k = 0; k < values.size(); ++k) out << (k ? ", " : "") << values[k];
  return out.str();
}

std::string action_list(const Instance& instance, const TeamAssignment& team) {
  std::ostringstream out;
  for (std::size_t k = 0; k < team.robots.size(); ++k) {
    const Action& a = robot_actions(instance, team.robots[k])[static_cast<std::size_t>(team.actions[k])];
    out << (k ? " " : "") << '[' << a.v << ", " << a.omega << ']';
  }
  return out.str();
}

/// The radio's accounting of a decentralized assignment (DESIGN.md §6), per robot too.
void print_network_report(std::ostream& out, const NetworkReport& network, int robots) {
  const double per_robot = robots > 0 ? 1.0 / robots : 0.0;
  out << "network: " << network.rounds << " rounds (graph diameter "
      << (network.diameter >= 0 ? std::to_string(network.diameter) : std::string("none: disconnected")) << "), "
      << network.broadcasts << " broadcasts, " << network.deliveries << " deliveries, " << network.bytes << " bytes ("
      << std::fixed << std::setprecision(1) << network.bytes * per_robot << " per robot)\n"
      << "evaluations: " << network.evaluations_max << " by the busiest robot, " << network.evaluations_total
      << " in all (" << network.evaluations_total * per_robot << " per robot)" << std::defaultfloat << '\n';
  out << "duplicated robots: " << joined(network.duplicated_robots) << '\n';
  out << "undecided robots: " << joined(network.undecided_robots) << '\n';
  out << "unmatched robots: " << joined(network.unmatched_robots) << '\n';
}

/// DESIGN.md §8: the backups, and the worst case under the attacks.
void print_resilience(std::ostream& out, const Instance& instance, const SolveResult& result) {
  for (const Backup& b : result.backups)
    out << "backup: robot " << b.robot << " on target " << b.target << ' '
        << action_list(instance, {.target = b.target, .robots = {b.robot}, .actions = {b.action}}) << '\n';
  if (const std::optional<Robustness>& r = result.robustness)
    out << "attacks " << r->attacks << ": robust value " << std::fixed << std::setprecision(6) << r->robust_value
        << (r->attack_exact ? " (exact)" : " (greedy attack, an upper bound)") << ", removing robots " << joined(r->attack)
        << "; value with no failure " << r->value_no_failure << std::defaultfloat << '\n';
}

}  // namespace

void print_text_report(std::ostream& out, const Instance& instance, const SolveResult& result) {
  const Assignment& assignment = result.assignment;
  out << to_string(assignment.algorithm) << " assignment, team size " << assignment.team_size << ", metric "
      << to_string(instance.metric) << '\n';
  out << std::left << std::setw(8) << "target" << std::setw(16) << "robots" << std::setw(36) << "actions [v, w]"
      << "quality\n";
  for (const TeamAssignment& team : assignment.teams)
    out << std::setw(8) << team.target << std::setw(16) << joined(team.robots) << std::setw(36)
        << action_list(instance, team) << std::fixed << std::setprecision(6) << team.quality
        << std::defaultfloat << '\n';
  out << (assignment.is_plan() ? "total " : "bound ") << std::fixed << std::setprecision(6) << assignment.value
      << std::defaultfloat << "  (" << assignment.seconds << " s)\n";
  out << "idle robots: " << joined(assignment.idle_robots) << '\n';
  out << "uncovered targets: " << joined(assignment.uncovered_targets) << '\n';
  for (const auto& [target, reason] : assignment.uncovered_reasons) out << "  target " << target << ": " << to_string(reason) << '\n';
  if (result.network) print_network_report(out, *result.network, static_cast<int>(instance.robots.size()));
  print_resilience(out, instance, result);
  if (assignment.table_kind == TableKind::sparse) out << "quality table: sparse (robots in reach only)\n";
}

void print_comparison(std::ostream& out, const std::vector<AlgorithmRun>& runs) {
  double optimum = 0.0;
  bool have_optimum = false;
  for (const AlgorithmRun& run : runs)
    if (run.algorithm == Algorithm::optimal && run.result) {
      optimum = run.result->assignment.value;
      have_optimum = true;
    }
  // With --attacks, each plan's worst case (DESIGN.md §8): its robust value, * when by the greedy attack.
  const auto attacked_run = std::find_if(runs.begin(), runs.end(), [](const AlgorithmRun& r) { return r.result && r.result->robustness; });
  const bool attacked = attacked_run != runs.end();
  out << std::left << std::setw(20) << "algorithm" << std::right << std::setw(14) << "value" << std::setw(12)
      << "/ optimal" << "  " << std::left << std::setw(18) << "kind" << std::right << std::setw(12) << "seconds";
  if (attacked) out << std::setw(16) << "robust value";
  out << '\n';
  for (const AlgorithmRun& run : runs) {
    out << std::left << std::setw(20) << to_string(run.algorithm);
    if (!run.result) {
      out << "skipped: " << run.skipped << '\n';
      continue;
    }
    const Assignment& a = run.result->assignment;
    const std::optional<Robustness>& robustness = run.result->robustness;
    const std::string kind = a.status == AssignmentStatus::upper_bound      ? "upper bound"
                             : a.status == AssignmentStatus::proven_optimal ? "proven optimal"
                             : a.status == AssignmentStatus::time_limited   ? "gap " + std::to_string(a.gap)
                                                                            : "assignment";
    out << std::right << std::fixed << std::setprecision(6) << std::setw(14) << a.value << std::setw(12);
    if (have_optimum && optimum > 0.0)
      out << std::setprecision(4) << a.value / optimum;
    else
      out << "-";
    out << "  " << std::left << std::setw(18) << kind << std::right << std::setprecision(6) << std::setw(12) << a.seconds;
    if (robustness)
      out << std::setw(15) << robustness->robust_value << (robustness->attack_exact ? " " : "*");
    else if (attacked)
      out << std::setw(16) << "-";  // a bound: no plan to attack
    out << std::defaultfloat << '\n';
  }
  if (attacked)
    out << "robust value: the summed quality after the worst " << attacked_run->result->robustness->attacks
        << " robot failures (* an upper bound, by the greedy attack)\n";
}

}  // namespace mrtt::cli
