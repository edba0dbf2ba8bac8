#pragma once
/// One planning step over a tracker's tracks (DESIGN.md §9), shared by the simulator, the ROS
/// planner and the decentralized loop. The confirmed tracks are planned first; only once each has
/// its team do the robots left idle plan over the tentative ones. A tentative track is mostly
/// clutter, and its large covariance promises a large reduction: planned together, clutter would
/// draw robots from the targets. A false *confirmed* track still draws a team, and a target with
/// no track draws none. With a search map the robots left idle search it instead, and the
/// tentative tracks draw none: a searching robot's scans confirm the real tentative tracks it
/// passes, while robots held by tentative tracks (mostly their own clutter, in their own region)
/// stop searching. On search.yaml with the one-step search, all targets were found in 1 of 20 runs
/// planning the tentative tracks, in 4 of 20 without (docs/tracking.md, "Search").

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "mrtt/estimation/ekf.hpp"
#include "mrtt/model/robot.hpp"
#include "mrtt/tracking/planner.hpp"
#include "mrtt/tracking/search_map.hpp"
#include "mrtt/tracking/track.hpp"

namespace mrtt {

/// Plans the robots with a pose (none: down) over the tracks `chosen` (indices into the tracks),
/// naming track `chosen[k]` as target `chosen[k]`; with `plan_renamed`, a planner's plan over the
/// chosen tracks alone (target k) becomes one.
using TrackSubsetPlanner = std::function<Plan(std::span<const std::optional<Pose>> poses, const std::vector<int>& chosen)>;

/// `plan`, a plan over the targets `chosen[0], chosen[1], ...` named 0, 1, ..., with its targets
/// renamed to those indices.
Plan plan_renamed(Plan plan, const std::vector<int>& chosen);

/// Whether fleet robot `robot`, left idle by the first plan `first` (over the confirmed tracks),
/// plans the tentative ones.
using SecondPhaseRule = std::function<bool(int robot, const Plan& first)>;

/// The confirmed-first step over `tracks` with any planner: `plan_subset` plans the confirmed
/// tracks with every robot up, then, unless `search` (a search map: the idle robots search), the
/// tentative ones with the robots it left idle that `joins` (none given: every one of them,
/// unless a confirmed track is uncovered). The two plans' values, teams, assigned commands and
/// network accounting add up.
Plan plan_confirmed_first(std::span<const std::optional<Pose>> poses, std::span<const Track> tracks, bool search,
                          const TrackSubsetPlanner& plan_subset, const SecondPhaseRule& joins = {});

/// Plans step `step` for the robots with a pose (none: down) over `tracks`, whose estimates
/// predicted to the step's end are `predicted` (one per track), with `planner`: the confirmed-first
/// step. The plan names track k as target k. The robots idle in the end search `search`, if given;
/// else the two plans' values add up.
/// Throws InvalidInput when `predicted` and `tracks` differ in size.
Plan plan_tracks(Planner& planner, int step, std::span<const std::optional<Pose>> poses, std::span<const Track> tracks,
                 std::span<const Estimate> predicted, const SearchMap* search = nullptr);

}  // namespace mrtt
