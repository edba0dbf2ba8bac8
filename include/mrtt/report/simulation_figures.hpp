#pragma once
/// The figures of a closed-loop run (the paper's Figs. 4-7) as standalone SVG documents.

#include <string>

#include "mrtt/format/figure_settings.hpp"
#include "mrtt/sim/simulator.hpp"

namespace mrtt {

/// Top views of the world at `figures.snapshot_times` (the step nearest each time,
/// clamped to the run, repeated steps drawn once; the last step when no time is given), side by
/// side on a shared, equal-aspect metre grid covering the world and everything drawn. Each target
/// has its own colour, and so do the robots in its team: true position (dot), estimate (cross)
/// with its 95 % confidence ellipse, the trails of the last `figures.trail_seconds`, and a thin
/// line from each team member to the estimate. Robots are triangles pointing along their heading:
/// filled in their target's colour when assigned, hollow when idle, grey with a cross when failed.
/// A decentralized run draws the step's radio links, dashed red where a message over one was lost.
/// Tracking from detections (steps with a DetectionRecord), the tracks are the estimates: each
/// step's detections (a target's a small dot in its colour, clutter a grey plus; a bearing-only
/// detection the ray from its robot out to the sensing range, a range-only one its circle's arc
/// across the field of view), tentative tracks dashed grey, confirmed ones solid with their ids in
/// the colour of the target GOSPA pairs them with, false ones (confirmed, no target) grey in a red
/// ring with a red id, and each team member's line to the track it was planned for; a robot whose
/// track stands for no target is grey.
/// Throws InvalidInput, located by step and robot or target (`steps[7].targets[1].truth.x`,
/// `steps[3].detection.reported[2].robot`), on an empty result, a non-finite number or an
/// out-of-range index, and on a non-finite `figures` time.
std::string render_snapshots_svg(const SimulationResult& result, const FigureSettings& figures = {});

/// Two panels over time sharing the x axis: tr(P) per target (thin) and its mean (thick; a log
/// axis when it spans more than two decades), and ‖ŷ − y‖ per target and their mean err_T; a
/// decentralized run adds a third, each target's belief spread and the worst target's; tracking
/// from detections, GOSPA² (thick) and its localisation, missed and false parts, which sum to it.
/// Throws like render_snapshots_svg, and when steps have different numbers of targets.
std::string render_tracking_svg(const SimulationResult& result);

}  // namespace mrtt
