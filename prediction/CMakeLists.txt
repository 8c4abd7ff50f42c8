# The libtorch-free part (reader, windows, metrics, Predictor interface, model-file checks).
add_subdirectory(data)
if(NOT COVNAV_WITH_TORCH)
  return()
endif()

# covnav::prediction: the predictors (kinematic, SFM, CovarianceNet and the learned baselines),
# their registry, training and calibration; libtorch stays in its private .cpp files.
covnav_add_library(NAME prediction SOURCES
  # predictors/: the kinematic and Social Force predictors, the goal predictor interface, the registry
  src/predictors/builtin_predictors.cpp
  src/predictors/goal_predictor.cpp
  src/predictors/kinematic_model.cpp
  src/predictors/kinematic_predictor.cpp
  src/predictors/predictor_registry.cpp
  src/predictors/social_force_fit.cpp
  src/predictors/social_force_fp.cpp
  src/predictors/social_force_model.cpp
  src/predictors/social_force_predictor.cpp
  src/predictors/social_force_training.cpp
  # networks/: the libtorch networks (CovarianceNet, the goal transformer, the learned baselines),
  # their training and the Eigen inference path with its dispatched kernels
  src/networks/covariance_net.cpp
  src/networks/covnet_mix.cpp
  src/networks/eigen_nn.cpp
  src/networks/eigen_social_lstm.cpp
  src/networks/eigen_trajectron.cpp
  src/networks/goal_transformer.cpp
  src/networks/learned_baselines.cpp
  src/networks/nn_data.cpp
  src/networks/nn_kernels.cpp
  src/networks/nn_kernels_avx2.cpp
  src/networks/nn_kernels_avx512.cpp
  src/networks/nn_kernels_sse2.cpp
  src/networks/nn_scene_data.cpp
  src/networks/nn_torch.cpp
  src/networks/social_lstm.cpp
  src/networks/trajectron.cpp
  # calibration/: the calibrated-tails predictors (scale mixtures, conformal sets, online calibration)
  src/calibration/calibrated_predictors.cpp
  src/calibration/calibration.cpp
  src/calibration/conformal.cpp
  src/calibration/scale_mixture.cpp
  # the trainer table and the synthetic walkers
  src/synthetic_walkers.cpp
  src/training.cpp)
target_link_libraries(covnav_prediction PUBLIC covnav::prediction_data
  PRIVATE Ceres::ceres nlohmann_json::nlohmann_json ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
target_compile_definitions(covnav_prediction PRIVATE COVNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The network kernels (GEMM of the Eigen inference path): one translation unit per instruction set,
# chosen at run time (core::activeIsa(), COVNAV_ISA overrides); only networks/nn_kernels_avx2.cpp gets
# AVX2 + FMA, only networks/nn_kernels_avx512.cpp AVX-512, and no Eigen code is compiled with
# those flags (networks/nn_kernels.h).
set_source_files_properties(src/networks/nn_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
# GCC 12 warns falsely about the _mm512_undefined_* values inside its own AVX-512 headers.
set_source_files_properties(src/networks/nn_kernels_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx2;-mfma;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
if(COVNAV_NN_ARCH)
  message(WARNING "COVNAV_NN_ARCH is gone: the network kernels pick AVX2 + FMA or SSE2 at run time "
                  "(set COVNAV_ISA=sse2 to force the baseline); the value is ignored.")
endif()
# The model-file checks (data/src/model_file_checks.h) are the module's own, shared by its two targets.
target_include_directories(covnav_prediction PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/data/src)
