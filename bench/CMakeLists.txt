find_package(benchmark REQUIRED)

# Google Benchmark programs; each prints its figures. Run: build/bin/bench_kinematic
add_executable(bench_kinematic kinematic_bench.cpp)
target_link_libraries(bench_kinematic PRIVATE covnav::prediction benchmark::benchmark)

# The collision module (disc probability and bounds, FCL world, distance field).
# Run: build/bin/bench_collision
add_executable(bench_collision collision_bench.cpp)
target_link_libraries(bench_collision PRIVATE covnav::collision benchmark::benchmark)

# The float FMA ceiling of one thread (AVX2 + FMA, AVX-512 where present), for putting bench
# predict's achieved rate beside the machine's. Run: build/bin/bench_fma_peak
add_executable(bench_fma_peak fma_peak.cpp)

# The HDR level of real many-component mixtures (trajectron's 25 per step): CPU time per truth
# and the error against a finer quadrature. Run: build/bin/bench_hdr [--predictor P --split S]
add_executable(bench_hdr hdr_bench.cpp)
target_link_libraries(bench_hdr PRIVATE covnav::prediction)

# The planner's cost-to-go field around the static map: build time per goal on the shipped
# episode sets' maps. Run: build/bin/bench_goal_distance scenarios/data/closed_loop/eth.yaml ...
add_executable(bench_goal_distance goal_distance_bench.cpp)
target_link_libraries(bench_goal_distance PRIVATE covnav::planner covnav::scenario_format)
target_include_directories(bench_goal_distance PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)

# The navigation loop's soak: 20,000 cycles over synthetic crowds with every fault class injected
# at random; prints exceptions, commands over the limits, peak RSS per quarter and the latency.
# Run: build/bin/bench_soak [--cycles N] [--seed S] [--fault-rate P]
add_executable(bench_soak soak_bench.cpp)
target_link_libraries(bench_soak PRIVATE covnav::scenarios)
