# The libtorch-free part (reader, windows, metrics, Predictor interface, model-file checks).
add_subdirectory(data)
if(NOT COVNAV_WITH_TORCH)
  return()
endif()

# covnav::prediction: the predictors (kinematic, SFM, CovarianceNet and the learned baselines),
# their registry, training and calibration; libtorch stays in its private .cpp files.
covnav_add_library(NAME prediction SOURCES
  src/builtin_predictors.cpp
  src/calibrated_predictors.cpp
  src/calibration.cpp
  src/conformal.cpp
  src/covariance_net.cpp
  src/covnet_mix.cpp
  src/eigen_nn.cpp
  src/eigen_social_lstm.cpp
  src/eigen_trajectron.cpp
  src/goal_predictor.cpp
  src/goal_transformer.cpp
  src/kinematic_model.cpp
  src/kinematic_predictor.cpp
  src/learned_baselines.cpp
  src/nn_data.cpp
  src/nn_scene_data.cpp
  src/nn_kernels.cpp
  src/nn_kernels_avx2.cpp
  src/nn_kernels_sse2.cpp
  src/nn_torch.cpp
  src/predictor_registry.cpp
  src/scale_mixture.cpp
  src/social_force.cpp
  src/social_force_fit.cpp
  src/social_force_fp.cpp
  src/social_force_model.cpp
  src/social_force_predictor.cpp
  src/social_force_training.cpp
  src/social_lstm.cpp
  src/synthetic_walkers.cpp
  src/training.cpp
  src/trajectron.cpp)
target_link_libraries(covnav_prediction PUBLIC covnav::prediction_data
  PRIVATE Ceres::ceres nlohmann_json::nlohmann_json ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
target_compile_definitions(covnav_prediction PRIVATE COVNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The network kernels (GEMM of the Eigen inference path): one translation unit per instruction set,
# chosen at run time (core::activeIsa(), COVNAV_ISA overrides); only nn_kernels_avx2.cpp gets
# AVX2 + FMA and no Eigen code is compiled with those flags (nn_kernels.h).
set_source_files_properties(src/nn_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
if(COVNAV_NN_ARCH)
  message(WARNING "COVNAV_NN_ARCH is gone: the network kernels pick AVX2 + FMA or SSE2 at run time "
                  "(set COVNAV_ISA=sse2 to force the baseline); the value is ignored.")
endif()
# The model-file checks (data/src/model_file_checks.h) are the module's own, shared by its two targets.
target_include_directories(covnav_prediction PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/data/src)
