#pragma once

#include <cstdint>
#include <string>

#include "covnav/scenarios/scenario.h"

namespace covnav::scenarios {

/// How the episodes of a set are drawn.
enum class EpisodeProtocol {
  /// The robot crosses the local pedestrian flow (the sets of docs/results.md until session 10).
  kCrossing,
  /// The protocol of published replay benchmarks: the robot replaces a recorded pedestrian
  /// (start and goal are that pedestrian's first and last recorded positions, start time their
  /// first time, the robot's initial heading and speed their first recorded velocity, the speed
  /// capped at the robot's; the pedestrian is removed from the crowd, Episode::replaces_agent).
  kReplace,
};
/// "crossing", "replace".
std::string episodeProtocolName(EpisodeProtocol protocol);
/// Parses episodeProtocolName(); throws covnav::Error naming the known values.
EpisodeProtocol parseEpisodeProtocol(const std::string& name);

/// Configuration of generateEpisodeSet() (`covnav scenarios generate`). Metres, seconds.
struct EpisodeSetOptions {
  EpisodeProtocol protocol = EpisodeProtocol::kCrossing;
  /// The development set (tuning), kept apart from the evaluation set: its scenario name gets
  /// "_dev". For kCrossing it is the same draw under another seed (use seed 2); for kReplace it
  /// takes the eligible pedestrians after the evaluation set's, in the same seeded order, so the
  /// two sets share no pedestrian.
  bool development = false;
  std::size_t episodes = 120;
  std::uint64_t seed = 1;
  /// kReplace: the replaced pedestrian's first and last positions at least this far apart.
  double replace_min_length_m = 4.0;
  /// kReplace: start and goal at least this far inside the map bounds (recorded tracks begin at
  /// the camera's edge; the planner treats the map edge as a wall).
  double replace_edge_margin_m = 0.5;
  /// kReplace: no other pedestrian within this of the start at the start time (an immediate
  /// contact nobody could avoid).
  double replace_start_clearance_m = 0.7;
  /// Static obstacles of a recorded scene: the cells of this size that no pedestrian's disc
  /// (body_radius_m around the recorded centre, linear between samples) ever touches in the
  /// whole recording; connected patches of fewer than min_obstacle_cells cells stay free (a spot
  /// nobody happened to cross is not a wall).
  double cell_m = 0.5;
  double body_radius_m = 0.3;
  int min_obstacle_cells = 4;
  /// Start-to-goal length, drawn uniformly, shortened (to no less than min) where the ends do
  /// not fit.
  double min_length_m = 4.0;
  double max_length_m = 10.0;
  /// Start and goal at least this far inside the map bounds (the robot must not be driven
  /// against the map's edge, which the planner treats as a wall).
  double edge_margin_m = 1.5;
  /// The crossing direction: perpendicular to the local pedestrian flow, turned by up to this.
  double crossing_jitter_rad = 0.5;
  /// No pedestrian within this of the start during the first second.
  double start_clearance_m = 1.2;
  /// At least this many distinct pedestrians pass within encounter_m of the straight line while
  /// a robot at full speed would drive it (the robot meets the flow).
  int min_encounters = 2;
  double encounter_m = 2.0;
  /// Success time limit factor (as ClosedLoopOptions): an episode starts no later than the
  /// crowd's end minus time_limit_factor x length / v_max.
  double time_limit_factor = 3.0;
  /// Episodes start at least this long after the crowd's first sample (observation history).
  double history_s = 3.2;
  /// Synthetic crowds are simulated this long (the template's duration is replaced).
  double synthetic_duration_s = 600.0;
  std::string validate() const;
};

/// What generateEpisodeSet() made.
struct EpisodeSet {
  Scenario scenario;                  ///< the template with episodes (and derived obstacles)
  std::size_t obstacle_cells = 0;     ///< never-entered cells turned into obstacles
  std::size_t free_patches_kept = 0;  ///< never-entered patches too small to be obstacles
  double flow_axis_rad = 0.0;         ///< the dominant walking axis of the whole crowd, in [0, pi)
  std::size_t attempts = 0;           ///< candidate episodes drawn (kReplace: pedestrians)
  std::size_t eligible = 0;           ///< kReplace: pedestrians that qualify
  double crowd_start_s = 0.0, crowd_end_s = 0.0;
  /// A short description for the file's header comment (how it was made, with the numbers).
  std::string summary;
};

/// Generates a reproducible set of closed-loop episodes from a template scenario (one of
/// scenarios/data/*.yaml): its map, robot and crowd source. For a recorded crowd the frame
/// window is dropped (the whole recording is the crowd) and the static obstacles are derived from
/// the never-entered cells (EpisodeSetOptions); a synthetic crowd keeps its obstacles and is
/// simulated for synthetic_duration_s. Episodes are spread over the crowd's time (episode k is
/// drawn in the k-th of `episodes` equal time slots, then anywhere if a slot yields none); each
/// crosses the local pedestrian flow at a pedestrian seen near that time (direction
/// perpendicular to the flow axis of the recorded displacements within 2 m, jittered), with both
/// ends free of obstacles (robot radius + 0.1 m), connected through free cells, clear of
/// pedestrians at the start, and at least min_encounters pedestrians met. Model set: the scene's
/// own split (written into the file). With EpisodeProtocol::kReplace each episode replaces one
/// recorded pedestrian instead (EpisodeSetOptions; its name gets "_replace"): every pedestrian
/// whose first and last positions are at least replace_min_length_m apart, both inside the map by
/// replace_edge_margin_m, clear of obstacles, connected through free cells, with no other
/// pedestrian within replace_start_clearance_m at its first time, and whose time limit ends
/// within the recording, qualifies; `episodes` of them are drawn in a seeded order (the
/// development set takes the next ones), sorted by start time. Deterministic given (template,
/// data, options). Throws covnav::Error for invalid options or when fewer than `episodes`
/// episodes can be found (the replace development set takes what remains, at least one).
EpisodeSet generateEpisodeSet(const Scenario& base, const std::string& data_root,
                              const EpisodeSetOptions& options);

}  // namespace covnav::scenarios
