cmake_minimum_required(VERSION 3.25)
project(Ira VERSION 0.1.0 DESCRIPTION "Digital Ira pipeline: scans to a real-time photoreal face"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(IRA_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
option(IRA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IRA_BUILD_TESTS "Build the GoogleTest suites" ON)
option(IRA_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(IRA_BUILD_APPS "Build the ira command-line tool" ON)
option(IRA_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
set(IRA_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Shared data folder used by tests labelled 'data' (overridden by $IRA_DATA at run time)")

find_program(IRA_CCACHE ccache)
if(IRA_CCACHE)
  # CCACHE_BASEDIR makes paths relative to the source tree, so fresh clones (CI) hit the cache.
  set(IRA_CCACHE_LAUNCHER "${CMAKE_COMMAND}" -E env "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}" "${IRA_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER ${IRA_CCACHE_LAUNCHER})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${IRA_CCACHE_LAUNCHER})
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")
include(IraDependencies)
include(IraHelpers)

if(IRA_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(libs)
if(IRA_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(IRA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(IRA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(IRA_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
