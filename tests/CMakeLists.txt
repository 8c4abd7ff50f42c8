find_package(GTest REQUIRED)
include(GoogleTest)

add_library(covnav_test_common STATIC common/test_data.cpp)
target_include_directories(covnav_test_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(covnav_test_common PUBLIC covnav::prediction GTest::gtest)

covnav_add_test(NAME covnav_core_tests
  SOURCES core/gaussian_test.cpp core/agent_track_test.cpp core/obstacles_test.cpp core/atomic_file_test.cpp
  LIBS covnav::core)
covnav_add_test(NAME covnav_prediction_tests
  SOURCES prediction/dataset_test.cpp prediction/windows_test.cpp prediction/metrics_test.cpp
          prediction/kinematic_predictor_test.cpp prediction/predictor_contract_test.cpp
          prediction/shared_data_test.cpp prediction/social_force_test.cpp prediction/goal_model_test.cpp
          prediction/golden_models_test.cpp prediction/deployment_test.cpp
          prediction/resampling_test.cpp
  LIBS covnav::prediction)
target_compile_definitions(covnav_prediction_tests PRIVATE COVNAV_TEST_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  COVNAV_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The network tests (CovarianceNet, the Eigen inference path against libtorch) include the private
# network headers and libtorch (slow to compile: the only test files that do).
covnav_add_test(NAME covnav_network_tests
  SOURCES prediction/covariance_net_test.cpp prediction/eigen_nn_test.cpp
  LIBS covnav::prediction)
target_include_directories(covnav_network_tests PRIVATE ${PROJECT_SOURCE_DIR}/prediction/src)
target_compile_definitions(covnav_network_tests PRIVATE COVNAV_TEST_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
if(COVNAV_NN_ARCH)
  target_compile_definitions(covnav_network_tests PRIVATE COVNAV_NN_ARCH_BUILD=1)
endif()
target_link_libraries(covnav_network_tests PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
covnav_add_test(NAME covnav_collision_tests
  SOURCES collision/disc_probability_test.cpp collision/bounds_test.cpp
          collision/normal_tail_test.cpp collision/collision_risk_test.cpp
          collision/plan_risk_test.cpp collision/convex_decomposition_test.cpp
          collision/static_world_test.cpp collision/distance_field_test.cpp
          collision/risk_costs_test.cpp collision/risk_calibration_test.cpp
          collision/polar_reference_test.cpp
  LIBS covnav::collision)

# The command line end to end (exit codes, messages, --test-file, JSON and plots).
add_test(NAME cli.EndToEnd COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:covnav_cli>)
set_tests_properties(cli.EndToEnd PROPERTIES TIMEOUT 900)

# cmake --install and a downstream find_package(covnav) project.
add_test(NAME install.DownstreamFindPackage
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/downstream/install_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/downstream)
set_tests_properties(install.DownstreamFindPackage PROPERTIES TIMEOUT 600)
