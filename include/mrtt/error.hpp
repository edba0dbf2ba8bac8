#pragma once
/// The exceptions the library throws: one family, `mrtt::Error`, with a class per kind of failure,
/// so that each front end (CLI, Python, ROS) can word the remedy in its own terms. No message
/// here names a command-line flag or a keyword argument.
///
/// - InvalidInput: the input is wrong (a field, a value, a file's contents); fix the input.
/// - LimitExceeded: the input is valid but the request is larger than a limit allows; raise the
///   limit or ask for less. Carries the numbers, so a front end can name its own option.
/// - IoError: a file or directory cannot be read or written, or an output exists and may not be
///   replaced. Carries the path and, when known, the system's error code.
/// - Unsupported: this processor or build lacks what was asked for (a vector instruction set).
/// - SolverError: a solver failed on valid input (CBC or Clp gave up, a tracking filter's estimate
///   left the representable range, an internal contradiction); not the user's doing.
/// - Stopped: the caller's stop request (a std::stop_token, e.g. set by SIGINT) ended a long call
///   before it finished; not a failure.
///
/// Error derives from std::runtime_error: every one of these is found only at run time, in data
/// or in the environment, and none is a broken precondition of the calling code (std::logic_error).

#include <stdexcept>
#include <string>
#include <system_error>

namespace mrtt {

/// The base of every exception the library throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad user input. `what()` reads "<where>: <problem>", where `where` locates the problem: a
/// JSON-style path such as `targets[3].covariance` or an option's name, optionally prefixed by
/// the file name and line (`a.json: targets[3].covariance`, `s.yaml:12: robots[0].pose`).
/// `problem` says what is wrong, never where.
class InvalidInput : public Error {
 public:
  InvalidInput(const std::string& where, const std::string& problem)
      : Error(where.empty() ? problem : where + ": " + problem), where_(where), problem_(problem) {}

  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string where_, problem_;
};

/// What a limit counts; each front end names its own option for it.
enum class Limit {
  memory_bytes,  ///< memory a request would need (ExecutionSettings::max_memory_bytes)
  assignments,   ///< feasible assignments exhaustive would enumerate (SolveOptions::max_combinations)
  evaluations,   ///< robust-optimal's (member set, joint action, survivors) evaluations (ExecutionSettings::max_evaluations)
  input_bytes,   ///< the size of an input file or text (InputLimits::max_file_bytes)
  tracks,        ///< tracks a tracker would hold after a step (AssociationSettings::max_tracks)
  search_cells,  ///< cells of a search map (SearchSettings::max_cells)
};

/// A refusal: the request would need `needed()`, above `limit()`, of what `kind()` counts.
/// `what()` states the request and both numbers, e.g. "the quality table for 40 robots in teams
/// of 3 and 10 targets needs 2 MiB, above the limit of 1 MiB", without the remedy.
class LimitExceeded : public Error {
 public:
  LimitExceeded(Limit kind, double needed, double limit, const std::string& message)
      : Error(message), kind_(kind), needed_(needed), limit_(limit) {}

  Limit kind() const { return kind_; }
  double needed() const { return needed_; }
  double limit() const { return limit_; }

 private:
  Limit kind_;
  double needed_, limit_;
};

/// A file or directory that cannot be read or written. `what()` reads "<path>: <problem>";
/// `code()` is the system's reason when known (std::errc::file_exists for an output that exists
/// and may not be replaced, no_such_file_or_directory for a missing input, ...), else empty.
class IoError : public Error {
 public:
  IoError(const std::string& path, const std::string& problem, std::error_code code = {})
      : Error(path + ": " + problem), path_(path), problem_(problem), code_(code) {}

  const std::string& path() const { return path_; }
  const std::string& problem() const { return problem_; }
  std::error_code code() const { return code_; }

 private:
  std::string path_, problem_;
  std::error_code code_;
};

/// What this processor or build cannot do, e.g. run AVX-512 kernels.
class Unsupported : public Error {
 public:
  using Error::Error;
};

/// A solver failed on valid input: CBC abandoned the search, Clp could not solve the LP, no
/// feasible solution was found within the time limit, or a simulated filter's estimate is no
/// longer finite and positive definite (the message names the step and the target).
class SolverError : public Error {
 public:
  using Error::Error;
};

/// A long call (a search, an exact attack, a network's rounds) saw its stop token requested and
/// gave up, returning nothing it computed; its caller keeps what finished before the call.
class Stopped : public Error {
 public:
  Stopped() : Error("stopped on request") {}
};

}  // namespace mrtt
