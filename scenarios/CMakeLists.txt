# covnav::scenarios: the experiment layer above prediction, collision and planner: the predictor
# evaluation (split average, risk calibration, tables, JSON and plots), synthetic crowds, the
# scenario format (format/: covnav::scenario_format, YAML), the closed loop (closed_loop/: runner, episode sets, report and replay
# writers).
find_package(yaml-cpp REQUIRED)

# The scenario format (YAML loader and writer), libtorch-free.
add_subdirectory(format)
if(NOT COVNAV_WITH_TORCH)
  return()
endif()

covnav_add_library(NAME scenarios SOURCES
  src/collision_bench.cpp
  src/plan_once.cpp
  src/predict_bench.cpp
  src/planner_bench.cpp
  src/predictor_evaluation.cpp
  src/predictor_report.cpp
  src/svg_plot.cpp
  src/svg_png.cpp
  src/soak.cpp
  src/synthetic_crowd.cpp
  src/closed_loop/crowd_motion.cpp
  src/closed_loop/demo.cpp
  src/closed_loop/episode_set.cpp
  src/closed_loop/evaluation.cpp
  src/closed_loop/loop_predictors.cpp
  src/closed_loop/parallel_run.cpp
  src/closed_loop/replay.cpp
  src/closed_loop/results.cpp
  src/closed_loop/runner.cpp
  src/closed_loop/tracker_model.cpp)
target_link_libraries(covnav_scenarios
  PUBLIC covnav::scenario_format covnav::navigation covnav::prediction
  PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
