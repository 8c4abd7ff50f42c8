covnav_add_library(NAME core SOURCES
  src/agent_track.cpp
  src/atomic_file.cpp
  src/closest_name.cpp
  src/cpu_clock.cpp
  src/gaussian2.cpp
  src/gaussian_mixture.cpp
  src/isa.cpp
  src/number_text.cpp
  src/obstacles.cpp
  src/progress.cpp
  src/quantile.cpp)
target_link_libraries(covnav_core PUBLIC Eigen3::Eigen)
