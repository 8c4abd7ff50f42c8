# A downstream project: finds an installed covnav and links its three deployment libraries.
# tests/downstream/install_test.sh configures, builds and runs it against a fresh install.
cmake_minimum_required(VERSION 3.22)
project(covnav_downstream CXX)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # the install test checks that no torch path is in them
find_package(covnav REQUIRED)
add_executable(downstream main.cpp)
# covnav::collision brings Ceres (its public risk_costs.h is a header of Ceres functors); no
# target brings libtorch's headers (covnav::prediction keeps them in its private sources).
target_link_libraries(downstream PRIVATE covnav::planner covnav::collision covnav::prediction)
# The example of docs/embedding.md: the navigation loop of covnav::navigation (below the
# experiment layer: no covnav::scenarios), with a registered predictor of covnav::prediction.
add_executable(embedding_example embedding_example.cpp)
target_link_libraries(embedding_example PRIVATE covnav::navigation covnav::prediction)
# The libtorch-free targets alone (the reader, windows and scenario loader): loads no libtorch.
add_executable(data_only data_only.cpp)
target_link_libraries(data_only PRIVATE covnav::prediction_data covnav::scenario_format)
