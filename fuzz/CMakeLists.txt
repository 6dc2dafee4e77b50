# libFuzzer targets, built with IRA_BUILD_FUZZ=ON by clang: `./setup --preset fuzz` (the preset also
# instruments the libraries with -fsanitize=fuzzer-no-link,address,undefined). Run, as .ci/run does:
#   mkdir -p build/fuzz/corpus
#   build/fuzz/fuzz/ira_fuzz_obj_reader -max_total_time=60 -rss_limit_mb=2048 \
#     build/fuzz/corpus tests/mesh/corpus
# (first folder: where new inputs go; tests/mesh/corpus: committed seeds). Add
# -dict=fuzz/obj.dict to steer mutations towards OBJ keywords. A crash writes crash-<sha1> in the
# working directory; reproduce with `build/fuzz/fuzz/ira_fuzz_obj_reader crash-<sha1>`.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "IRA_BUILD_FUZZ needs clang and libFuzzer: use `cmake --preset fuzz`")
endif()

set(IRA_FUZZ_SANITIZERS -fsanitize=fuzzer,address,undefined)

add_executable(ira_fuzz_obj_reader obj_reader_fuzz.cpp)
target_link_libraries(ira_fuzz_obj_reader PRIVATE ira::mesh ira_build_flags)
target_compile_options(ira_fuzz_obj_reader PRIVATE ${IRA_FUZZ_SANITIZERS}
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(ira_fuzz_obj_reader PRIVATE ${IRA_FUZZ_SANITIZERS})
