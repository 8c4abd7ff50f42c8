find_package(GTest REQUIRED)
include(GoogleTest)

add_library(covnav_test_common STATIC common/test_data.cpp)
target_include_directories(covnav_test_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(covnav_test_common PUBLIC covnav::prediction_data GTest::gtest)

covnav_add_test(NAME covnav_core_tests
  SOURCES core/gaussian_test.cpp core/agent_track_test.cpp core/obstacles_test.cpp core/atomic_file_test.cpp
          core/number_text_test.cpp core/quantile_test.cpp
  LIBS covnav::core)
# The libtorch-free part of prediction (covnav::prediction_data): the reader, windows, splits,
# metrics and HDR levels, and the model-file checks (a private header of the module).
covnav_add_test(NAME covnav_prediction_data_tests
  SOURCES prediction/dataset_test.cpp prediction/windows_test.cpp prediction/metrics_test.cpp
          prediction/calibration_split_test.cpp prediction/hdr_test.cpp
          prediction/model_file_checks_test.cpp
  LIBS covnav::prediction_data)
target_include_directories(covnav_prediction_data_tests PRIVATE ${PROJECT_SOURCE_DIR}/prediction/data/src)
target_link_libraries(covnav_prediction_data_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(covnav_prediction_data_tests PRIVATE
  COVNAV_TEST_MODELS_DIR="${PROJECT_SOURCE_DIR}/models" COVNAV_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
covnav_add_test(NAME covnav_collision_tests
  SOURCES collision/disc_probability_test.cpp collision/bounds_test.cpp
          collision/normal_tail_test.cpp collision/collision_risk_test.cpp
          collision/plan_risk_test.cpp collision/convex_decomposition_test.cpp
          collision/static_world_test.cpp collision/distance_field_test.cpp
          collision/risk_costs_test.cpp collision/risk_calibration_test.cpp
          collision/batch_risk_test.cpp
          collision/polar_reference_test.cpp collision/shared_draw_test.cpp
  LIBS covnav::collision)
# The batch kernels again on the SSE2 path chosen through the environment (the default run tests
# every instruction set the CPU has through BatchRiskOptions::isa; this one tests the switch too).
add_test(NAME collision.BatchRiskSse2
  COMMAND covnav_collision_tests --gtest_filter=BatchRisk*:Isa*)
set_tests_properties(collision.BatchRiskSse2 PROPERTIES ENVIRONMENT COVNAV_ISA=sse2 TIMEOUT 900)

# The planner: dynamics, continuous-time risk, chance-constrained search, refinement, fallback.
# Its tests of synthetic crowds (scenarios::makeSyntheticCrowd, sampleCrowd) and the refinement
# test need covnav::scenarios (which links prediction); without torch they are left out
# (COVNAV_TEST_WITHOUT_SCENARIOS).
if(COVNAV_WITH_TORCH)
  covnav_add_test(NAME covnav_planner_tests
    SOURCES planner/planner_test.cpp planner/refinement_test.cpp planner/plan_property_test.cpp
      planner/goal_distance_test.cpp planner/appearance_map_test.cpp planner/risk_model_test.cpp
    LIBS covnav::planner covnav::scenarios)
  # The refinement test reaches the private refinement header and Ceres.
  target_include_directories(covnav_planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
  target_link_libraries(covnav_planner_tests PRIVATE Ceres::ceres)
else()
  covnav_add_test(NAME covnav_planner_tests
    SOURCES planner/planner_test.cpp planner/goal_distance_test.cpp
      planner/appearance_map_test.cpp planner/risk_model_test.cpp LIBS covnav::planner)
  target_include_directories(covnav_planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
  target_compile_definitions(covnav_planner_tests PRIVATE COVNAV_TEST_WITHOUT_SCENARIOS)
endif()
# The navigation runtime (libtorch-free: also in the sanitizer build).
covnav_add_test(NAME covnav_navigation_tests
  SOURCES navigation/closest_approach_test.cpp navigation/navigation_loop_test.cpp
    navigation/risk_budget_test.cpp navigation/controllers_test.cpp navigation/orca_test.cpp
    navigation/navigation_faults_test.cpp
  LIBS covnav::navigation)
# The controllers' tests read their private headers (navigation/src/controllers/).
target_include_directories(covnav_navigation_tests PRIVATE ${PROJECT_SOURCE_DIR}/navigation/src)
# The scenario format (covnav::scenario_format, libtorch-free).
covnav_add_test(NAME covnav_scenario_format_tests SOURCES scenarios/scenario_test.cpp
  LIBS covnav::scenario_format)
target_compile_definitions(covnav_scenario_format_tests PRIVATE COVNAV_TEST_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")

if(COVNAV_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(NOT COVNAV_WITH_TORCH)
  return()
endif()

# ---- libtorch-linked: prediction, networks, scenarios, the CLI, the installed package ---------
covnav_add_test(NAME covnav_prediction_tests
  SOURCES prediction/kinematic_predictor_test.cpp prediction/predictor_contract_test.cpp
          prediction/shared_data_test.cpp prediction/social_force_test.cpp prediction/goal_model_test.cpp
          prediction/golden_models_test.cpp prediction/deployment_test.cpp
          prediction/resampling_test.cpp prediction/calibration_methods_test.cpp
          prediction/nested_selection_test.cpp
  LIBS covnav::prediction nlohmann_json::nlohmann_json)
target_compile_definitions(covnav_prediction_tests PRIVATE COVNAV_TEST_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  COVNAV_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The network tests (CovarianceNet, the Eigen inference path against libtorch) include the private
# network headers and libtorch (slow to compile: the only test files that do).
covnav_add_test(NAME covnav_network_tests
  SOURCES prediction/covariance_net_test.cpp prediction/eigen_nn_test.cpp
          prediction/nn_kernels_test.cpp prediction/social_lstm_test.cpp
          prediction/trajectron_test.cpp prediction/online_gsm_test.cpp
  LIBS covnav::prediction)
target_include_directories(covnav_network_tests PRIVATE ${PROJECT_SOURCE_DIR}/prediction/src
  ${PROJECT_SOURCE_DIR}/prediction/data/src)
target_compile_definitions(covnav_network_tests PRIVATE COVNAV_TEST_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  COVNAV_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(covnav_network_tests PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
# The network kernels again on the SSE2 path chosen through the environment: the kernels
# themselves, libtorch parity, the golden figures of every committed model and the predictor
# contract (the default run uses AVX2 + FMA where the CPU has it).
add_test(NAME prediction.NetworksSse2
  COMMAND covnav_network_tests --gtest_filter=NnKernels*:EigenNn*:SocialLstm.Eigen*:SocialLstm.Golden*:Trajectron.Eigen*:Trajectron.Golden*)
add_test(NAME prediction.GoldenAndContractSse2
  COMMAND covnav_prediction_tests --gtest_filter=GoldenModels*:PredictorContract*)
set_tests_properties(prediction.NetworksSse2 prediction.GoldenAndContractSse2 PROPERTIES
  ENVIRONMENT COVNAV_ISA=sse2 TIMEOUT 900)
# The command line end to end (exit codes, messages, --test-file, JSON and plots).
add_test(NAME cli.EndToEnd COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:covnav_cli>)
set_tests_properties(cli.EndToEnd PROPERTIES TIMEOUT 900)

# The same seed gives the same JSON (timing fields removed) for evaluate, plan and run.
add_test(NAME cli.Deterministic COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism_test.sh $<TARGET_FILE:covnav_cli>)
set_tests_properties(cli.Deterministic PROPERTIES TIMEOUT 600)

# covnav train killed (SIGKILL) in epochs 2 and 3 and resumed: no epoch lost but the interrupted
# one, the previous model intact until the end, the same model as an uninterrupted training.
add_test(NAME cli.TrainingSurvivesKill COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_kill_test.sh $<TARGET_FILE:covnav_cli>)
set_tests_properties(cli.TrainingSurvivesKill PROPERTIES TIMEOUT 600)

# The closed-loop analysis that the issue-32 bound is counted with (scripts/loss_diagnostics.py
# best-of), on hand-made rows.
find_program(COVNAV_PYTHON3 python3 REQUIRED)
add_test(NAME scripts.BestOf COMMAND ${COVNAV_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/best_of_test.py)
# The per-pair table of the online scale mixture's prior strength and forgetting (issue 28,
# scripts/online_pairs.py): the rule's pick and the test counts, on hand-made rows.
add_test(NAME scripts.OnlinePairs COMMAND ${COVNAV_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/online_pairs_test.py)

# Every tracked C++ file as clang-format writes it (scripts/check-format.sh names the ones that
# are not, with the command that fixes them).
add_test(NAME format.ClangFormat COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)

# The bad-input corpus (tests/data/bad/manifest.tsv): each file's error text, a non-zero exit, no
# signal, nothing written.
add_test(NAME cli.BadInput COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_test.sh $<TARGET_FILE:covnav_cli>)
set_tests_properties(cli.BadInput PROPERTIES TIMEOUT 300)

# A closed-loop HTML replay opened in headless Chromium: every frame renders without script errors.
add_test(NAME cli.ReplayRendersInChromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/replay_browser_test.sh $<TARGET_FILE:covnav_cli>)
set_tests_properties(cli.ReplayRendersInChromium PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# cmake --install and a downstream find_package(covnav) project.
add_test(NAME install.DownstreamFindPackage
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/downstream/install_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/downstream)
set_tests_properties(install.DownstreamFindPackage PROPERTIES TIMEOUT 600)

covnav_add_test(NAME covnav_scenarios_tests
  SOURCES scenarios/closed_loop_test.cpp scenarios/demo_test.cpp scenarios/synthetic_crowd_test.cpp
          scenarios/svg_png_test.cpp
    scenarios/soak_test.cpp scenarios/tracker_model_test.cpp scenarios/predictor_evaluation_test.cpp
  LIBS covnav::scenarios ZLIB::ZLIB nlohmann_json::nlohmann_json)
# The tracker model's test reads its private header (scenarios/src/closed_loop/).
target_include_directories(covnav_scenarios_tests PRIVATE ${PROJECT_SOURCE_DIR}/scenarios/src)
target_compile_definitions(covnav_scenarios_tests PRIVATE COVNAV_TEST_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")

# The Python module (python/, docs/python.md): the pytest suite of tests/python with the
# interpreter the module was built for, against the CLI and a C++ program making the same calls
# (tests/python/cpp_reference.cpp), and the examples of examples/python writing their PNGs into
# the build tree.
if(TARGET covnav_python)
  add_executable(covnav_python_reference python/cpp_reference.cpp)
  target_link_libraries(covnav_python_reference PRIVATE covnav::prediction covnav::planner
    covnav::collision)
  set_target_properties(covnav_python_reference PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  set(covnav_python_env
    PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
    COVNAV_CLI=$<TARGET_FILE:covnav_cli>
    COVNAV_PYTHON_REFERENCE=$<TARGET_FILE:covnav_python_reference>)
  add_test(NAME python.Bindings
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python.Examples
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/examples_test.sh ${Python3_EXECUTABLE}
      ${PROJECT_SOURCE_DIR}/examples/python ${PROJECT_BINARY_DIR}/python_examples)
  set_tests_properties(python.Bindings python.Examples PROPERTIES
    ENVIRONMENT "${covnav_python_env}" TIMEOUT 300)
  set_tests_properties(python.Examples PROPERTIES SKIP_RETURN_CODE 77)
endif()
