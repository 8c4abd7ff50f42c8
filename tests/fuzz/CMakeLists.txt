# libFuzzer targets (clang -fsanitize=fuzzer, with the sanitizers of the build: scripts/fuzz.sh
# configures build-asan/ with AddressSanitizer + UndefinedBehaviorSanitizer and coverage for all of
# covnav's code). Each input either passes or is refused with covnav::Error; any other exception,
# a sanitizer report or a broken invariant is a finding. Seed corpora: corpus/<target>/.
function(covnav_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  # Every seed once (no fuzzing): the corpus still passes and the target still builds and runs.
  add_test(NAME fuzz.${name}.Corpus
    COMMAND ${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.${name}.Corpus PROPERTIES TIMEOUT 120)
endfunction()

# The ETH/UCY reader (prediction::parseTrajectoryText) and the windows built from what it reads.
covnav_add_fuzzer(fuzz_trajectory_reader SOURCES trajectory_reader_fuzzer.cpp
  LIBS covnav::prediction_data)
# The scenario format: parseScenario, and scenarioToYaml read back.
covnav_add_fuzzer(fuzz_scenario_loader SOURCES scenario_loader_fuzzer.cpp
  LIBS covnav::scenario_format)
# The model-file checks that fence libtorch: the archive structure of a .pt file and its metadata.
covnav_add_fuzzer(fuzz_model_file SOURCES model_file_fuzzer.cpp
  LIBS covnav::prediction_data nlohmann_json::nlohmann_json)
target_include_directories(fuzz_model_file PRIVATE ${PROJECT_SOURCE_DIR}/prediction/data/src)
