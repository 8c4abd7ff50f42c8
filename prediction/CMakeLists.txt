covnav_add_library(NAME prediction SOURCES
  src/builtin_predictors.cpp
  src/dataset.cpp
  src/evaluation.cpp
  src/goal_predictor.cpp
  src/kinematic_predictor.cpp
  src/metrics.cpp
  src/observation.cpp
  src/predictor_registry.cpp
  src/splits.cpp
  src/windows.cpp)
target_link_libraries(covnav_prediction PUBLIC covnav::core PRIVATE Ceres::ceres)
target_compile_definitions(covnav_prediction PRIVATE COVNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
