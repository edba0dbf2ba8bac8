#pragma once
/// A closed-loop run as one self-contained HTML page that replays it in any browser.

#include <string>

#include "mrtt/format/figure_settings.hpp"
#include "mrtt/sim/simulator.hpp"

namespace mrtt {

/// The page: a top view of the world on a <canvas> (robots coloured by status, true targets,
/// estimates with 95% covariance ellipses, trails of `figures.trail_seconds`, team links), a
/// legend, play/pause, a step slider, a speed selector, and charts of the mean covariance trace
/// and the mean estimation error err_T with a cursor at the shown step. Everything is inline
/// (no network access); the run is embedded as JSON in <script id="replay-data">, with every
/// '<' written as \u003c so no string can end the script element. The URL hash "#step=N" opens
/// the page at step N. A run that tracked detections (steps with a DetectionRecord) also draws
/// each step's detections (clutter apart) and its live tracks, as snapshots.svg does, and its
/// teams' lines go to their tracks; InvalidInput names a detection or track it cannot draw.
///
/// Opened with the URL hash "#selfcheck" the page plays a few steps by itself, checks that the
/// step advanced and the canvas is drawn (and, tracking detections, that the frame drew every
/// detection and live track of its step, reported in data-detections and data-tracks), and
/// writes "ok", "fail: <why>" or "error: <message>" to the body's data-selfcheck attribute (for
/// headless browser tests).
std::string render_replay_html(const SimulationResult& result, const FigureSettings& figures = {});

}  // namespace mrtt
