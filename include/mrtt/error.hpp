#pragma once
/// The exception every reader and validator throws for bad input.

#include <stdexcept>
#include <string>

namespace mrtt {

/// Bad user input. `what()` reads "<where>: <problem>", where `where` is a JSON-style path
/// such as `targets[3].covariance`, optionally prefixed by the file name.
class InvalidInput : public std::invalid_argument {
 public:
  InvalidInput(const std::string& where, const std::string& problem)
      : std::invalid_argument(where.empty() ? problem : where + ": " + problem), where_(where), problem_(problem) {}

  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string where_, problem_;
};

}  // namespace mrtt
