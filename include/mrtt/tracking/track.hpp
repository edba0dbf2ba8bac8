#pragma once
/// A track: the tracker's belief that a target exists, and where it is (DESIGN.md §9).

#include <string_view>

#include "mrtt/estimation/ekf.hpp"

namespace mrtt {

enum class TrackStatus { tentative, confirmed, deleted };

/// "tentative", "confirmed" or "deleted".
std::string_view to_string(TrackStatus status);

struct Track {
  int id = 0;  ///< never reused within one tracker
  TrackStatus status = TrackStatus::tentative;
  Estimate estimate{};  ///< at the tracker's time
  int hits = 0;         ///< steps with a detection, the birth step included
  int misses = 0;       ///< consecutive steps in which the track was expected but not detected
  int age = 0;          ///< steps lived, the birth step included
  double birth_time = 0.0;
};

}  // namespace mrtt
