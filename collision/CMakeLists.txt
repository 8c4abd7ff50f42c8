# covnav::collision: Gaussian collision probabilities and bounds, plan risk, risk calibration,
# Ceres risk costs and the FCL static world. Depends on covnav::core only (never prediction or
# libtorch). FCL stays private; Ceres is public because risk_costs.h is a header of Ceres functors.
find_package(fcl 0.7 REQUIRED)

covnav_add_library(NAME collision SOURCES
  src/batch_risk.cpp
  src/batch_risk_avx2.cpp
  src/batch_risk_avx512.cpp
  src/batch_risk_sse2.cpp
  src/collision_risk.cpp
  src/convex_decomposition.cpp
  src/disc_cases.cpp
  src/disc_probability.cpp
  src/distance_field.cpp
  src/normal_tail.cpp
  src/plan_risk.cpp
  src/risk_calibration.cpp
  src/shared_draw.cpp
  src/static_world.cpp)
target_link_libraries(covnav_collision
  PUBLIC covnav::core Ceres::ceres
  PRIVATE fcl)
# errno is never read: lets the compiler inline sqrt in the quadrature loops.
target_compile_options(covnav_collision PRIVATE -fno-math-errno)
# The batch kernels: one translation unit per instruction set, chosen at run time
# (core::activeIsa()); only batch_risk_avx2.cpp gets AVX2 + FMA, only batch_risk_avx512.cpp
# AVX-512, and batch_risk_kernel.h keeps
# everything those units compile in an anonymous namespace, so nothing built for AVX2 can be
# linked into the baseline path.
set_source_files_properties(src/batch_risk_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
# GCC 12 warns falsely about the _mm512_undefined_* values inside its own AVX-512 headers.
set_source_files_properties(src/batch_risk_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx2;-mfma;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
