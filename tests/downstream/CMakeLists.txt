cmake_minimum_required(VERSION 3.22)
project(covnav_downstream CXX)
find_package(covnav REQUIRED)
add_executable(downstream main.cpp)
# covnav::collision brings Ceres (its public risk_costs.h is a header of Ceres functors).
target_link_libraries(downstream PRIVATE covnav::prediction covnav::collision)
