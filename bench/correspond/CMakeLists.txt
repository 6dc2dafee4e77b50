# Correspondence speed (issue 9): preview-mode Update at 1024^2 and the full 4096^2 run, with the
# warp error of each mode against the synthetic ground truth. blendshape_error.sh is the accuracy
# bench (end to end to vertex errors).
#   cmake --build build/release --target ira_bench_correspond
#   build/release/bench/correspond/ira_bench_correspond S/jawOpen S/neutral [--mode both] [--size 1024]
add_executable(ira_bench_correspond correspond_bench.cpp "${PROJECT_SOURCE_DIR}/apps/ira/scan_truth.cpp")
target_include_directories(ira_bench_correspond PRIVATE "${PROJECT_SOURCE_DIR}/apps/ira")
target_link_libraries(ira_bench_correspond PRIVATE ira::correspond ira::face ira::core CLI11::CLI11
                                                   nlohmann_json::nlohmann_json ira_build_flags)
add_dependencies(ira_bench ira_bench_correspond)
