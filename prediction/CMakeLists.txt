covnav_add_library(NAME prediction SOURCES
  src/builtin_predictors.cpp
  src/covariance_net.cpp
  src/dataset.cpp
  src/evaluation.cpp
  src/goal_predictor.cpp
  src/goal_transformer.cpp
  src/kinematic_predictor.cpp
  src/metrics.cpp
  src/nn_data.cpp
  src/nn_torch.cpp
  src/observation.cpp
  src/predictor_registry.cpp
  src/social_force.cpp
  src/social_force_fit.cpp
  src/social_force_fp.cpp
  src/social_force_model.cpp
  src/social_force_predictor.cpp
  src/splits.cpp
  src/training.cpp
  src/windows.cpp)
target_link_libraries(covnav_prediction PUBLIC covnav::core
  PRIVATE Ceres::ceres nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
target_compile_definitions(covnav_prediction PRIVATE COVNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
