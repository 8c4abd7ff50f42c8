# covnav::scenarios: the experiment layer above prediction, collision and planner: synthetic
# crowds, the scenario format (YAML), and later the closed loop and the report writers.
find_package(yaml-cpp REQUIRED)

covnav_add_library(NAME scenarios SOURCES
  src/plan_once.cpp
  src/planner_bench.cpp
  src/scenario.cpp
  src/synthetic_crowd.cpp)
target_link_libraries(covnav_scenarios
  PUBLIC covnav::planner covnav::prediction
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
