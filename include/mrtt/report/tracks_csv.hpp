#pragma once
/// tracks.csv (docs/formats.md): the tracks after every tracker step, one row per track.

#include <span>
#include <string>
#include <vector>

#include "mrtt/tracking/track.hpp"

namespace mrtt {

/// The header line: step,stamp,track,status,x,y,cov_xx,cov_xy,cov_yy,target.
std::string tracks_csv_header();

/// Appends one row per track of step `step` at `stamp`: the live tracks and those deleted in the
/// step (status `deleted`). `targets[k]` is the true target GOSPA paired track k with, or −1;
/// empty (no truth, as for recorded detections): the target column is left empty.
void append_tracks_csv(std::string& csv, int step, double stamp, std::span<const Track> tracks,
                       std::span<const int> targets = {});

}  // namespace mrtt
