// mrtt.robust_value and mrtt.greedy_attack (DESIGN.md §8), with mrtt.Attack, mrtt.Backup and
// mrtt.Robustness (Result.backups, Result.robustness).
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "conversions.hpp"
#include "mrtt/resilient/robust_value.hpp"
#include "mrtt/solve/solve_result.hpp"

namespace mrtt::python {

void bind_resilient(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<Backup>(m, "Backup", "A robot beyond a covered target's primary team.")
      .def_readonly("target", &Backup::target)
      .def_readonly("robot", &Backup::robot)
      .def_readonly("action", &Backup::action, "Index into the robot's action set.")
      .def("__repr__", [](const Backup& b) {
        return py::str("mrtt.Backup(target={}, robot={}, action={})").format(b.target, b.robot, b.action);
      });
  py::class_<Robustness>(m, "Robustness", "A plan's worst case under `attacks` robot failures (Result.robustness).")
      .def_readonly("attacks", &Robustness::attacks)
      .def_readonly("robust_value", &Robustness::robust_value, "Summed quality after the worst removal found.")
      .def_readonly("attack", &Robustness::attack, "The robots removed, increasing.")
      .def_readonly("attack_exact", &Robustness::attack_exact, "False: a greedy attack's upper bound.")
      .def_readonly("value_no_failure", &Robustness::value_no_failure);
  py::class_<Attack>(m, "Attack", "Robots removed from a plan and its summed quality without them.")
      .def_readonly("robots", &Attack::robots)
      .def_readonly("value", &Attack::value)
      .def("__repr__", [](const Attack& a) { return py::str("mrtt.Attack(robots={}, value={})").format(a.robots, a.value); });

  m.def(
      "robust_value",
      [](py::handle instance, const SolveResult& plan, int attacks, double max_combinations) {
        return robust_value(to_instance(instance), {plan.assignment, plan.backups}, attacks, max_combinations);
      },
      "instance"_a, "plan"_a, "attacks"_a, py::kw_only(), "max_combinations"_a = 1e9, R"doc(
The exact worst case of ``plan`` (an mrtt.Result of ``instance``) when ``attacks`` of its robots
fail: every removal set is tried. Raises mrtt.LimitExceeded above ``max_combinations`` sets.
)doc");
  m.def(
      "greedy_attack",
      [](py::handle instance, const SolveResult& plan, int attacks) {
        return greedy_attack(to_instance(instance), {plan.assignment, plan.backups}, attacks);
      },
      "instance"_a, "plan"_a, "attacks"_a, R"doc(
``attacks`` times, removes the robot of ``plan`` whose loss costs most: an upper bound on
robust_value, at any size.
)doc");
}

}  // namespace mrtt::python
