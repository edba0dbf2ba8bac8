#pragma once
/// Upper bounds on the optimum, for judging how close an assignment is.

#include "mrtt/assign/assignment.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/quality/quality_table.hpp"

namespace mrtt {

/// The paper's relaxed-Hungarian bound: a linear sum assignment whose rows are (team, joint
/// action) and columns targets, so a robot may take several actions at once (different rows
/// sharing robots). The result has relaxed = true; its teams may share robots.
///
/// The rows are never stored: streaming over all of them, each target keeps its M best rows,
/// which suffices (in an optimal relaxed assignment a target using a row outside its own top M
/// can swap to one of them that no other target uses), so the LSAP has at most M² rows.
/// With fewer than n·M robots it still covers every target, so it stays an upper bound.
Assignment relaxed_hungarian(const Instance& instance, int threads = 1);

/// The LP relaxation of the set-packing MILP on w(S, j), solved with CLP: relaxed = true.
/// Equal to the optimum for n = 1 (the assignment polytope is integral).
Assignment lp_bound(const QualityTable& table);

}  // namespace mrtt
