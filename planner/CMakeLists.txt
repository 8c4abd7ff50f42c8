# covnav::planner: the risk-aware kinodynamic planner. OMPL control-based search (SST, RRT,
# KPIECE1) with the chance constraint enforced in the state, Ceres refinement of the controls
# against the Mahalanobis barrier and static clearance of covnav::collision. Depends on
# covnav::collision (and core); never on prediction or libtorch. OMPL stays private.
find_package(ompl REQUIRED)

covnav_add_library(NAME planner SOURCES
  src/appearance_map.cpp
  src/crowd_risk.cpp
  src/goal_distance.cpp
  src/ompl_adapters.cpp
  src/ompl_benchmark.cpp
  src/plan_json.cpp
  src/planning_world.cpp
  src/refinement.cpp
  src/risk_aware_planner.cpp
  src/risk_models/chance_any.cpp
  src/risk_models/chance_shared_draw.cpp
  src/risk_models/margin.cpp
  src/risk_models/registry.cpp
  src/risk_models/set.cpp
  src/robot_model.cpp)
target_link_libraries(covnav_planner
  PUBLIC covnav::collision
  PRIVATE ${OMPL_LIBRARIES} nlohmann_json::nlohmann_json)
target_include_directories(covnav_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_compile_options(covnav_planner PRIVATE -fno-math-errno)
