// mrtt.NetworkReport (Result.network) and mrtt.RobotPlanner: one robot's planner, for users who
// carry its messages over their own transport.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "conversions.hpp"
#include "mrtt/decentralized/robot_planner.hpp"
#include "mrtt/error.hpp"

namespace mrtt::python {

namespace {

py::bytes as_bytes(const std::vector<std::uint8_t>& data) {
  return {reinterpret_cast<const char*>(data.data()), data.size()};
}

/// The robot's view: of a whole instance (robot is one of its robots), or, when num_robots is
/// given, the view itself: a dict holding only this robot, its team_size that of the fleet.
RobotView to_view(py::handle step, int robot, std::optional<int> num_robots) {
  if (!num_robots) {
    const Instance instance = to_instance(step);
    if (robot < 0 || robot >= static_cast<int>(instance.robots.size()))
      throw InvalidInput("robot", std::to_string(robot) + " is not one of the instance's " +
                                      std::to_string(instance.robots.size()) + " robots");
    return robot_view(instance, robot);
  }
  if (!py::isinstance<py::dict>(step)) throw py::type_error("step: with num_robots, a dict of this robot's view");
  // The dict is the step with this robot only, in the instance format. One robot is fewer than a
  // team of n, which the instance reader refuses: it is read as a team of one, and the view takes
  // the fleet's n.
  py::dict fields = py::reinterpret_borrow<py::dict>(step).attr("copy")();
  const int team_size = fields.contains("team_size") ? fields["team_size"].cast<int>() : 1;
  fields["team_size"] = 1;
  const Instance own = to_instance(fields);
  if (own.robots.size() != 1)
    throw InvalidInput("num_robots", "given, so the step must hold this robot only, but it has " +
                                         std::to_string(own.robots.size()));
  RobotView view = robot_view(own, 0);
  view.robot = robot, view.num_robots = *num_robots, view.settings.team_size = team_size;
  return view;
}

}  // namespace

void bind_decentralized(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<NetworkReport>(m, "NetworkReport", "What a decentralized assignment cost the radio (DESIGN.md §6).")
      .def_readonly("rounds", &NetworkReport::rounds, "Rounds until the last robot decided.")
      .def_property_readonly(
          "diameter",
          [](const NetworkReport& n) { return n.diameter >= 0 ? std::optional(n.diameter) : std::nullopt; },
          "Of the communication graph; None when it is disconnected (null in the result JSON).")
      .def_readonly("broadcasts", &NetworkReport::broadcasts)
      .def_readonly("deliveries", &NetworkReport::deliveries, "(sender, receiver) pairs that arrived.")
      .def_readonly("bytes", &NetworkReport::bytes, "Sent, in the documented binary encoding.")
      .def_readonly("evaluations_max", &NetworkReport::evaluations_max, "Quality evaluations of the busiest robot.")
      .def_readonly("evaluations_total", &NetworkReport::evaluations_total)
      .def_readonly("duplicated_robots", &NetworkReport::duplicated_robots,
                    "In a team whose target a better team also claimed.")
      .def_readonly("undecided_robots", &NetworkReport::undecided_robots, "Still undecided at max_rounds: idle.")
      .def_readonly("unmatched_robots", &NetworkReport::unmatched_robots,
                    "Committed to a team another member did not commit to: idle.")
      .def("__repr__", [](const NetworkReport& n) {
        return py::str("mrtt.NetworkReport(rounds={}, broadcasts={}, bytes={})").format(n.rounds, n.broadcasts, n.bytes);
      });

  py::class_<RobotPlanner>(m, "RobotPlanner", R"doc(
One robot's planner of a decentralized assignment; the transport is the caller's.

Each round, call ``outbox()`` on every robot and hand each bytes object it returns (None: the
robot is silent) to ``receive()`` of the robots that hear it, then start the next round. The
messages are the documented binary encoding (docs/decentralized.md), so any transport can carry
them. ``decided`` and ``decision`` say what the robot settled on. Past ``max_rounds`` every robot
has decided: one still undecided then stays idle and says so (``timed_out``), so a loop "until
every robot decided" ends.
)doc")
      .def(py::init([](const std::string& algorithm, py::handle step, int robot, std::optional<int> num_robots,
                       std::optional<int> hops, std::optional<int> max_rounds, double drop_probability) {
             return RobotPlanner(to_algorithm(algorithm, "algorithm"), to_view(step, robot, num_robots),
                                 {.hops = hops, .max_rounds = max_rounds, .drop_probability = drop_probability});
           }),
           "algorithm"_a, "step"_a, "robot"_a, py::kw_only(), "num_robots"_a = py::none(), "hops"_a = py::none(),
           "max_rounds"_a = py::none(), "drop_probability"_a = 0.0, R"doc(
``algorithm``: "gather", "distributed-greedy" or "auction". ``step``: the planning step as
mrtt.Instance() accepts it, either the whole instance (``robot`` is then an index into its
robots) or, with ``num_robots``, a dict of only what this robot knows: its own pose, sensor and
actions as the one robot, every target's estimate, the fleet's settings (team_size included). ``hops`` (≥ 1; None:
unlimited) and ``max_rounds`` (None: the algorithm's own bound) as in mrtt.solve's communication.
``drop_probability``: the transport's loss, as far as known (in [0, 1]); above 0 the planner repairs
losses and waits for them, so that they cost rounds, not value (docs/decentralized.md "Losses").
)doc")
      .def(
          "outbox",
          [](RobotPlanner& planner) -> std::optional<py::bytes> {
            if (std::optional<Message> message = planner.outbox()) return as_bytes(encode(*message));
            return std::nullopt;
          },
          "Starts the next round: the message to broadcast to every neighbour, or None.")
      .def(
          "receive",
          [](RobotPlanner& planner, const py::bytes& message) {
            const std::string_view data = message;
            planner.receive(decode({reinterpret_cast<const std::uint8_t*>(data.data()), data.size()}));
          },
          "message"_a, "A neighbour's broadcast of this round; bad bytes raise ValueError.")
      .def_property_readonly("robot", &RobotPlanner::robot)
      .def_property_readonly("decided", &RobotPlanner::decided)
      .def_property_readonly(
          "decision",
          [](const RobotPlanner& planner) -> py::object {
            const Decision& d = planner.decision();
            if (!planner.decided() || d.idle()) return py::none();
            return py::dict("target"_a = d.target, "team"_a = d.team, "actions"_a = d.actions, "quality"_a = d.quality);
          },
          "Once decided: {target, team, actions, quality} (team: increasing robot indices, actions aligned "
          "with it), or None for idle (and while undecided).")
      .def_property_readonly("decided_round", &RobotPlanner::decided_round,
                             "Rounds started when it decided (max_rounds when it timed out); 0 before.")
      .def_property_readonly("timed_out", &RobotPlanner::timed_out,
                             "True when the robot was still undecided after max_rounds: the outbox() call after the last "
                             "round makes it decided, on staying idle (decision None).")
      .def_property_readonly("evaluations", &RobotPlanner::evaluations, "Quality evaluations this robot computed.")
      .def("__repr__", [](const RobotPlanner& p) {
        return py::str("mrtt.RobotPlanner(robot={}, decided={})").format(p.robot(), p.decided());
      });
}

}  // namespace mrtt::python
