# covnav::collision: Gaussian collision probabilities and bounds, plan risk, risk calibration,
# Ceres risk costs and the FCL static world. Depends on covnav::core only (never prediction or
# libtorch). FCL stays private; Ceres is public because risk_costs.h is a header of Ceres functors.
find_package(fcl 0.7 REQUIRED)

covnav_add_library(NAME collision SOURCES
  src/collision_risk.cpp
  src/convex_decomposition.cpp
  src/disc_probability.cpp
  src/distance_field.cpp
  src/normal_tail.cpp
  src/plan_risk.cpp
  src/risk_calibration.cpp
  src/static_world.cpp)
target_link_libraries(covnav_collision
  PUBLIC covnav::core Ceres::ceres
  PRIVATE fcl)
# errno is never read: lets the compiler inline sqrt in the quadrature loops.
target_compile_options(covnav_collision PRIVATE -fno-math-errno)
