cmake_minimum_required(VERSION 3.22)
project(covnav VERSION 0.1.0 LANGUAGES CXX)

# covnav: risk-aware robot navigation through human crowds.
# Layout and dependency direction: docs/architecture.md (core <- prediction, collision <- planner
# <- scenarios <- apps).

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COVNAV_BUILD_TESTS "Build the GoogleTest suites" ON)
option(COVNAV_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(BUILD_SHARED_LIBS "Build the covnav libraries as shared libraries" ON)
# OFF builds only the code that does not link libtorch (core, collision, planner,
# covnav::prediction_data, covnav::scenario_format) and its tests: the sanitizer and fuzzing
# build (scripts/sanitize.sh, scripts/fuzz.sh, clang). The CLI and everything torch-linked need ON.
option(COVNAV_WITH_TORCH "Build the libtorch-linked libraries, the CLI and the benchmarks" ON)
# libFuzzer targets (tests/fuzz/, clang only): the ETH/UCY reader, the scenario loader and the
# model-file checks.
option(COVNAV_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
# The Python module (python/, docs/python.md): built when pybind11 and Python 3 are found (Debian's
# pybind11-dev and python3-dev; the tests need python3-numpy, python3-pytest, python3-matplotlib).
option(COVNAV_PYTHON "Build the Python module covnav (python/) when pybind11 is found" ON)
set(COVNAV_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
  "Where the Python package covnav is installed, relative to the prefix")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
# Relative run paths: a copied or installed tree finds its libraries in ../lib.
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

include(cmake/CovnavHelpers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Gzipped episode files (covnav report reads the committed results/closed_loop/*.jsonl.gz).
find_package(ZLIB REQUIRED)
if(COVNAV_WITH_TORCH)
  find_package(CLI11 REQUIRED)
  # libtorch (Debian libtorch-dev): used only inside prediction/src (goal predictor, CovarianceNet).
  find_package(Torch REQUIRED)
endif()
if(COVNAV_PYTHON AND COVNAV_WITH_TORCH)
  # Debian's interpreter, whose numpy and pytest the packages install (a pyenv python3 on PATH
  # has neither); -DPython3_EXECUTABLE=... picks another.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 interpreter")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG)
  endif()
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(STATUS "covnav: no Python 3 development files or pybind11 (pybind11-dev, "
                   "python3-dev): the Python module is not built")
  endif()
endif()

add_subdirectory(core)
add_subdirectory(prediction)
add_subdirectory(collision)
add_subdirectory(planner)
add_subdirectory(navigation)
add_subdirectory(scenarios)
if(COVNAV_WITH_TORCH)
  add_subdirectory(apps)
  if(pybind11_FOUND)
    add_subdirectory(python)
  endif()
  if(COVNAV_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
endif()

if(COVNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- install / export -------------------------------------------------------------------------
include(CMakePackageConfigHelpers)
install(EXPORT covnavTargets NAMESPACE covnav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/covnav)
configure_package_config_file(cmake/covnavConfig.cmake.in
  ${PROJECT_BINARY_DIR}/covnavConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/covnav)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/covnavConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/covnavConfig.cmake ${PROJECT_BINARY_DIR}/covnavConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/covnav)
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/covnav/models
  FILES_MATCHING PATTERN "*.pt" PATTERN "*.json" PATTERN "README.md"
  PATTERN "checkpoints" EXCLUDE)
# The shipped scenarios (plan-once templates, closed-loop episode sets): `covnav demo` and
# prediction::resolveScenariosDir find them in share/covnav/scenarios.
install(DIRECTORY scenarios/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/covnav/scenarios)
