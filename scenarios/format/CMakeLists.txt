# covnav::scenario_format: the scenario format v1 (docs/scenarios.md): loadScenario() and
# parseScenario() read and validate YAML, scenarioToYaml() writes it, loadOccupancyGrid() reads
# ROS map_server grids. Builds on covnav::planner (the robot and planner options a scenario holds)
# and yaml-cpp (private); never on prediction or libtorch, so the sanitizer and fuzzing builds
# (scripts/sanitize.sh, scripts/fuzz.sh) cover it.
covnav_add_library(NAME scenario_format SOURCES src/scenario.cpp src/tracker_options.cpp)
target_link_libraries(covnav_scenario_format
  PUBLIC covnav::planner covnav::navigation
  PRIVATE yaml-cpp)
