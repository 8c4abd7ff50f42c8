#pragma once

#include <string>

#include "covnav/scenarios/closed_loop/runner.h"
#include "covnav/scenarios/scenario.h"

namespace covnav::scenarios {

/// Writes a self-contained HTML replay of one episode (from EpisodeResult::trace, so run with
/// ClosedLoopOptions::record_trace): static obstacles, the pedestrians, each cycle's predictions
/// (mean paths with 1-sigma ellipses) and plan, the robot disc with its driven path, the goal,
/// and a time slider with a play button. Everything (data and script) is inside the file: it
/// opens from disk in a browser, without a server or network. On load the script draws every
/// frame once and reports "ok: rendered N frames" (or the script error) in the element
/// #status, which the headless-browser test reads. Throws covnav::Error when the trace is empty.
void writeReplayHtml(const std::string& path, const Scenario& scenario,
                     const EpisodeResult& result);

/// Writes a picture of one episode as SVG: static obstacles, every pedestrian's path during the
/// episode (thin, grey), the robot's driven path coloured by time, start, goal, and the
/// collision point if there was one. Throws covnav::Error when the trace is empty.
void writeEpisodeSvg(const std::string& path, const Scenario& scenario,
                     const EpisodeResult& result);

}  // namespace covnav::scenarios
