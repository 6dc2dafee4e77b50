# Performance-capture stage benchmark (not run by CI; minutes). Writes JSON.
#   build/release/bench/capture/ira_bench_capture_graph --out capture_bench.json
add_executable(ira_bench_capture_graph capture_graph_bench.cpp)
target_link_libraries(ira_bench_capture_graph PRIVATE ira::capture ira::face ira::flow ira::image ira::core ira_build_flags)
target_compile_definitions(ira_bench_capture_graph PRIVATE IRA_BENCH_DATA_DIR="${IRA_DATA_DIR}")
add_dependencies(ira_bench ira_bench_capture_graph)
# [SOLVE] The coupled tracking solve (issue 12; docs/capture-solve.md). Needs graph folders made by
# `ira synth capture` + `ira capture graph --full`:
#   build/release/bench/capture/ira_bench_capture_solve --graph speech_graph --out solve_bench.json
add_executable(ira_bench_capture_solve solve_bench.cpp)
target_link_libraries(ira_bench_capture_solve PRIVATE ira::capture ira::face ira::flow ira::core ira_build_flags)
target_compile_definitions(ira_bench_capture_solve PRIVATE IRA_BENCH_DATA_DIR="${IRA_DATA_DIR}")
add_dependencies(ira_bench ira_bench_capture_solve)
# [SOLVE] Keyframe error split into rigid / non-rigid parts per configuration (docs/capture-solve.md).
#   build/release/bench/capture/ira_bench_capture_solve_drift --graph speech_graph --runs base,trueinit
add_executable(ira_bench_capture_solve_drift solve_drift_bench.cpp)
target_link_libraries(ira_bench_capture_solve_drift PRIVATE ira::capture ira::face ira::flow ira::core ira_build_flags)
target_compile_definitions(ira_bench_capture_solve_drift PRIVATE IRA_BENCH_DATA_DIR="${IRA_DATA_DIR}")
add_dependencies(ira_bench ira_bench_capture_solve_drift)
# [SOLVE] Accuracy of the static-to-frame flows (relit statics) per flow method against the true
# flows (docs/capture-solve.md, "Static flow accuracy"):
#   build/release/bench/capture/ira_bench_capture_static_flows --graph speech_graph --methods graph,ira
add_executable(ira_bench_capture_static_flows static_flow_bench.cpp)
target_link_libraries(ira_bench_capture_static_flows PRIVATE ira::capture ira::face ira::flow ira::image ira::core ira_build_flags)
target_compile_definitions(ira_bench_capture_static_flows PRIVATE IRA_BENCH_DATA_DIR="${IRA_DATA_DIR}")
add_dependencies(ira_bench ira_bench_capture_static_flows)
