# covnav::prediction_data: the libtorch-free part of prediction: the ETH/UCY reader, windows,
# splits and the data/models folder resolution, observations and their resampling, the Predictor
# interface, the metrics (HDR levels included), the window evaluation and the prediction JSON
# Lines writer, the Social Force Model's equations (social_force.h: the SFM predictors and the
# social-force robot of covnav::navigation use them), and the checks a model file's header and metadata pass before libtorch reads it.
# Depends on covnav::core only; covnav::prediction (the predictors and networks) builds on it, and
# the sanitizer and fuzzing builds (scripts/sanitize.sh, scripts/fuzz.sh) cover it without torch.
covnav_add_library(NAME prediction_data SOURCES
  src/calibration_split.cpp
  src/dataset.cpp
  src/evaluation.cpp
  src/folders.cpp
  src/hdr.cpp
  src/metrics.cpp
  src/model_file_checks.cpp
  src/observation.cpp
  src/prediction_io.cpp
  src/predictor.cpp
  src/resampling.cpp
  src/social_force.cpp
  src/splits.cpp
  src/windows.cpp)
target_link_libraries(covnav_prediction_data PUBLIC covnav::core
  PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(covnav_prediction_data PRIVATE COVNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
