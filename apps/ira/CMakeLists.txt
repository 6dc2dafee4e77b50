# The `ira` command-line tool: one file per subcommand, thin over the libraries.
file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(ira ${sources})
target_link_libraries(ira PRIVATE ira::core ira::image ira::mesh ira::face ira::flow ira::correspond CLI11::CLI11 ira_build_flags
                          OpenImageIO::OpenImageIO embree TBB::tbb)  # the last three: versions only
target_compile_definitions(ira PRIVATE IRA_DEFAULT_DATA_DIR="${IRA_DATA_DIR}")
foreach(module video rig render bake stress stress_gpu capture)  # modules that joined later
  if(TARGET ira_${module})
    target_link_libraries(ira PRIVATE ira::${module})
  endif()
endforeach()
set_target_properties(ira PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
