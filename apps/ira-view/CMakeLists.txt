# `ira-view`: the windowed viewer (GLFW window, Vulkan swapchain, Dear ImGui panel) over ira::render.
# The Dear ImGui GLFW and Vulkan backends ship as sources (Debian libimgui-dev); they are compiled
# here without warnings (third-party code), decompressed first when the package gzipped them.
set(ira_view_backends "")
foreach(backend imgui_impl_glfw imgui_impl_vulkan)
  set(src "${IRA_IMGUI_BACKENDS_DIR}/${backend}.cpp")
  if(NOT EXISTS "${src}" AND EXISTS "${src}.gz")
    set(out "${CMAKE_CURRENT_BINARY_DIR}/imgui_backends/${backend}.cpp")
    if(NOT EXISTS "${out}")
      file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/imgui_backends")
      execute_process(COMMAND gzip -dc "${src}.gz" OUTPUT_FILE "${out}" RESULT_VARIABLE rc)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "could not decompress ${src}.gz")
      endif()
    endif()
    set(src "${out}")
  endif()
  if(NOT EXISTS "${src}")
    message(FATAL_ERROR "Dear ImGui backend ${backend}.cpp not found in ${IRA_IMGUI_BACKENDS_DIR}")
  endif()
  list(APPEND ira_view_backends "${src}")
endforeach()
set_source_files_properties(${ira_view_backends} PROPERTIES COMPILE_OPTIONS "-w")

file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
# The eyes of `ira render` scenes (apps/ira/scene_eyes.cpp) are shared with the viewer.
add_executable(ira-view ${sources} "${CMAKE_CURRENT_SOURCE_DIR}/../ira/scene_eyes.cpp" ${ira_view_backends})
target_include_directories(ira-view PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../ira")
find_path(IRA_IMGUI_BACKEND_INCLUDE imgui_impl_vulkan.h PATHS /usr/include/imgui/backends
          "${IRA_IMGUI_BACKENDS_DIR}" NO_DEFAULT_PATH)
target_include_directories(ira-view PRIVATE "${IRA_IMGUI_BACKEND_INCLUDE}")
target_link_libraries(ira-view PRIVATE ira::core ira::image ira::mesh ira::face ira::render ira::rig
                                       glfw PkgConfig::IMGUI Vulkan::Vulkan CLI11::CLI11 ira_build_flags)
target_link_libraries(ira-view PRIVATE ira::correspond)  # [CORR] ira-view correspond
target_link_libraries(ira-view PRIVATE ira::bake)  # scene_eyes.cpp: caustics and reflection-occlusion bakes
target_compile_definitions(ira-view PRIVATE IRA_DEFAULT_DATA_DIR="${IRA_DATA_DIR}")
set_target_properties(ira-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
