# Benchmarks: each prints a table. Targets for speed live here, never in timed unit tests.
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE handdrive_sim handdrive_warnings)
target_compile_definitions(sim_bench PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")
