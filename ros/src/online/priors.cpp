#include "priors.hpp"

#include <string>

#include "mrtt/error.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt::online {

void validate_priors(std::span<const Estimate> priors, std::size_t targets) {
  if (priors.size() != targets)
    throw InvalidInput("priors", std::to_string(priors.size()) + " estimates for " + std::to_string(targets) + " targets");
  for (std::size_t j = 0; j < priors.size(); ++j) {
    const std::string where = "priors[" + std::to_string(j) + "]";
    if (!priors[j].mean.allFinite()) throw InvalidInput(where + ".mean", "not finite");
    validate_covariance(priors[j].covariance, where + ".covariance");
  }
}

}  // namespace mrtt::online
