ira_add_library(stress DEPS ira::rig ira::bake ira::face ira::mesh ira::image ira::core PRIVATE_DEPS TBB::tbb nlohmann_json::nlohmann_json)
# ira::stress_gpu: the run-time side that needs the renderer (gpu/: StressComparison), built only
# where ira::render is (not in the sanitizer build); `ira` links it when present
# (apps/ira/CMakeLists.txt).
if(TARGET ira_render)
  file(GLOB stress_gpu_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gpu/src/*.cpp")
  add_library(ira_stress_gpu ${stress_gpu_sources})
  add_library(ira::stress_gpu ALIAS ira_stress_gpu)
  target_include_directories(ira_stress_gpu PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/gpu/include")
  target_link_libraries(ira_stress_gpu PUBLIC ira_stress ira::render ira::rig ira::face PRIVATE ira_build_flags)
endif()
