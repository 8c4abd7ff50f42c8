add_executable(covnav_cli
  covnav/main.cpp
  covnav/cli_common.cpp
  covnav/cmd_bench.cpp
  covnav/cmd_bench_planner.cpp
  covnav/cmd_bench_predict.cpp
  covnav/cmd_calibrate.cpp
  covnav/cmd_demo.cpp
  covnav/cmd_evaluate.cpp
  covnav/cmd_plan.cpp
  covnav/cmd_predict.cpp
  covnav/cmd_predictors.cpp
  covnav/cmd_risk.cpp
  covnav/cmd_run.cpp
  covnav/cmd_train.cpp)
target_link_libraries(covnav_cli PRIVATE covnav::prediction covnav::collision covnav::planner covnav::scenarios nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(covnav_cli PRIVATE -Wall -Wextra)
target_compile_definitions(covnav_cli PRIVATE COVNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(covnav_cli PROPERTIES OUTPUT_NAME covnav)
install(TARGETS covnav_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
