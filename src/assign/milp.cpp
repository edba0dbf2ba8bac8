#include "assign/milp.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <CglClique.hpp>
#include <CglProbing.hpp>
#include <CglZeroHalf.hpp>
#include <CoinPackedMatrix.hpp>

#include "mrtt/error.hpp"

namespace mrtt::detail {

OsiClpSolverInterface load_unit_box(const ColumnModel& model) {
  const int cols = static_cast<int>(model.objective.size());
  std::vector<int> length(static_cast<std::size_t>(cols));
  for (std::size_t c = 0; c < length.size(); ++c) length[c] = static_cast<int>(model.start[c + 1] - model.start[c]);
  const CoinPackedMatrix matrix(true, model.rows(), cols, model.start.back(), model.element.data(), model.index.data(),
                                model.start.data(), length.data());
  const std::vector<double> col_lower(static_cast<std::size_t>(cols), 0.0), col_upper(static_cast<std::size_t>(cols), 1.0);
  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  solver.loadProblem(matrix, col_lower.data(), col_upper.data(), model.objective.data(), model.row_lower.data(),
                     model.row_upper.data());
  return solver;
}

void configure_cbc(CbcModel& model, const CbcSettings& settings) {
  model.setLogLevel(0);
  model.solver()->messageHandler()->setLogLevel(0);
  model.setCutoffIncrement(1e-9);
  model.setAllowableGap(1e-9);
  model.setAllowableFractionGap(0.0);
  if (settings.seconds) {
    model.setUseElapsedTime(true);  // CBC's default clock is CPU time, summed over threads
    model.setMaximumSeconds(*settings.seconds);
  }
  if (settings.threads > 1 && CbcModel::haveMultiThreadSupport()) {
    model.setNumberThreads(settings.threads);
    model.setThreadMode(1);  // deterministic
  }
  // The model keeps copies of the generators.
  CglProbing probing;
  probing.setUsingObjective(1);
  CglClique clique;
  clique.setStarCliqueReport(false);
  clique.setRowCliqueReport(false);
  model.addCutGenerator(&probing, -99, "Probing");
  model.addCutGenerator(&clique, -99, "Clique");
  if (settings.zero_half_cuts) {
    CglZeroHalf zero_half;
    model.addCutGenerator(&zero_half, -99, "ZeroHalf");
  }
}

void branch_and_bound(CbcModel& model, const char* what) {
  model.branchAndBound();
  if (model.isAbandoned()) throw SolverError(std::string(what) + ": CBC abandoned the search");
}

double relative_gap(double value, double bound) { return std::max(0.0, bound - value) / std::max(std::abs(value), 1e-12); }

}  // namespace mrtt::detail
