covnav_add_library(NAME prediction SOURCES
  src/builtin_predictors.cpp
  src/covariance_net.cpp
  src/dataset.cpp
  src/eigen_nn.cpp
  src/evaluation.cpp
  src/folders.cpp
  src/goal_predictor.cpp
  src/goal_transformer.cpp
  src/kinematic_model.cpp
  src/kinematic_predictor.cpp
  src/metrics.cpp
  src/nn_data.cpp
  src/nn_torch.cpp
  src/observation.cpp
  src/prediction_io.cpp
  src/predictor_registry.cpp
  src/resampling.cpp
  src/social_force.cpp
  src/social_force_fit.cpp
  src/social_force_fp.cpp
  src/social_force_model.cpp
  src/social_force_predictor.cpp
  src/splits.cpp
  src/training.cpp
  src/windows.cpp)
target_link_libraries(covnav_prediction PUBLIC covnav::core
  PRIVATE Ceres::ceres nlohmann_json::nlohmann_json ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
target_compile_definitions(covnav_prediction PRIVATE COVNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The Eigen network kernels (single-scene inference) are GEMM bound; built for a newer instruction
# set they run 2-3x faster. Opt-in, since the library then needs such a CPU: e.g.
# -DCOVNAV_NN_ARCH=x86-64-v3 (AVX2 + FMA) or native. Eigen's alignment stays at 16 bytes and its
# heap blocks come from plain malloc in that file, as in the rest of the build, so that matrices
# allocated in one file and freed in another stay compatible (Eigen's way of mixing SIMD levels).
set(COVNAV_NN_ARCH "" CACHE STRING
  "-march for prediction/src/eigen_nn.cpp (e.g. x86-64-v3 or native); empty = compiler default")
if(COVNAV_NN_ARCH)
  set_source_files_properties(src/eigen_nn.cpp PROPERTIES
    # GCC 12 warns inside its own AVX-512 intrinsics headers when Eigen uses them.
    COMPILE_OPTIONS "-march=${COVNAV_NN_ARCH};$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>"
    COMPILE_DEFINITIONS
    "EIGEN_MAX_ALIGN_BYTES=16;EIGEN_MAX_STATIC_ALIGN_BYTES=16;EIGEN_MALLOC_ALREADY_ALIGNED=1")
endif()
