#include "text_report.hpp"

#include <iomanip>
#include <sstream>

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

}  // namespace

void print_text_report(std::ostream& out, const Instance& instance, const Assignment& assignment) {
  out << assignment.algorithm << " assignment, team size " << assignment.team_size << ", metric "
      << to_string(instance.metric) << '\n';
  out << std::left << std::setw(8) << "target" << std::setw(16) << "robots" << std::setw(36) << "actions [v, w]"
      << "quality\n";
  for (const TeamAssignment& team : assignment.teams)
    out << std::setw(8) << team.target << std::setw(16) << joined(team.robots) << std::setw(36)
        << action_list(instance, team) << std::fixed << std::setprecision(6) << team.quality
        << std::defaultfloat << '\n';
  out << (assignment.relaxed ? "bound " : "total ") << std::fixed << std::setprecision(6) << assignment.value
      << std::defaultfloat << "  (" << assignment.seconds << " s)\n";
  out << "idle robots: " << joined(assignment.idle_robots) << '\n';
  out << "uncovered targets: " << joined(assignment.uncovered_targets) << '\n';
}

}  // namespace mrtt::cli
