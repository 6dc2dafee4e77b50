# Module helpers. Each library lives in libs/<name>/{include/ira/<name>,src}; each test folder
# tests/<name>/ holds one <header>_test.cpp per public header, plus <header>_data_test.cpp for
# tests that read ../shared/data (labelled `data`).

add_library(ira_build_flags INTERFACE)
target_compile_options(ira_build_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
  -Wno-missing-field-initializers
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>  # GCC 12 false positives in std::string operator+ (PR 105329)
  $<$<BOOL:${IRA_WARNINGS_AS_ERRORS}>:-Werror>)
if(IRA_SANITIZE)
  target_compile_options(ira_build_flags INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(ira_build_flags INTERFACE -fsanitize=address,undefined)
endif()

# ira_add_library(<name> [DEPS ...] [PRIVATE_DEPS ...])
# Builds every libs/<name>/src/*.cpp into ira_<name> (alias ira::<name>).
function(ira_add_library name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
  add_library(ira_${name} ${sources})
  add_library(ira::${name} ALIAS ira_${name})
  target_include_directories(ira_${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
                                         PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
  target_link_libraries(ira_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} ira_build_flags)
endfunction()

# ira_add_test(<module> [DEPS ...])
# tests/<module>/*_test.cpp (not *_data_test.cpp) -> ira_<module>_tests, label `unit`.
# tests/<module>/*_data_test.cpp -> ira_<module>_data_tests, label `data`.
# Test names are prefixed "<module>/", so `ctest -R ^mesh/` runs one module.
# DATA_GROUPS <name>=<gtest filter> ...: the data tests matching the filter run as one ctest test
# "<module>/<name>" (one process), for tests that share an expensive static fixture (a rendered
# capture): ctest runs every other test as its own process, which would rebuild the fixture once
# per test.
function(ira_add_test module)
  cmake_parse_arguments(ARG "" "" "DEPS;DATA_GROUPS" ${ARGN})
  file(GLOB all CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
  set(unit_sources)
  set(data_sources)
  foreach(file IN LISTS all)
    if(file MATCHES "_data_test\\.cpp$")
      list(APPEND data_sources "${file}")
    else()
      list(APPEND unit_sources "${file}")
    endif()
  endforeach()
  foreach(kind unit data)
    if(kind STREQUAL "unit")
      set(target ira_${module}_tests)
      set(sources ${unit_sources})
    else()
      set(target ira_${module}_data_tests)
      set(sources ${data_sources})
    endif()
    if(NOT sources OR (kind STREQUAL "data" AND NOT IRA_BUILD_DATA_TESTS))
      continue()
    endif()
    add_executable(${target} ${sources})
    target_link_libraries(${target} PRIVATE ${ARG_DEPS} ira_test_support GTest::gtest GTest::gmock
                                            ira_build_flags)
    set(grouped "")
    if(kind STREQUAL "data")
      foreach(group IN LISTS ARG_DATA_GROUPS)
        string(REGEX MATCH "^([^=]+)=(.+)$" matched "${group}")
        if(NOT matched)
          message(FATAL_ERROR "ira_add_test(${module}): DATA_GROUPS entry '${group}' is not <name>=<gtest filter>")
        endif()
        add_test(NAME "${module}/${CMAKE_MATCH_1}" COMMAND ${target} "--gtest_filter=${CMAKE_MATCH_2}"
                 WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
        set_tests_properties("${module}/${CMAKE_MATCH_1}" PROPERTIES LABELS data)
        string(APPEND grouped ":${CMAKE_MATCH_2}")
      endforeach()
    endif()
    set(filter "")
    if(grouped)
      string(SUBSTRING "${grouped}" 1 -1 grouped)
      set(filter TEST_FILTER "-${grouped}")
    endif()
    gtest_discover_tests(${target}
      WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
      TEST_PREFIX "${module}/"
      PROPERTIES LABELS ${kind}
      DISCOVERY_TIMEOUT 60
      ${filter})
  endforeach()
endfunction()
