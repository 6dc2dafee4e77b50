ira_add_test(stress DEPS ira::stress ira::rig ira::bake ira::face ira::mesh ira::image ira::core)
# The GPU form of the edge-length stress (libs/render deform_stress.comp) against the CPU measure;
# only where the renderer is built (not in the sanitizer build). Runs on lavapipe.
if(TARGET ira_render)
  add_executable(ira_stress_gpu_tests gpu/gpu_stress_test.cpp)
  target_include_directories(ira_stress_gpu_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/render")
  target_link_libraries(ira_stress_gpu_tests PRIVATE ira::stress ira::render ira_test_support GTest::gtest
                                                     ira_build_flags)
  gtest_discover_tests(ira_stress_gpu_tests WORKING_DIRECTORY "${CMAKE_BINARY_DIR}" TEST_PREFIX "stress/"
                       PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
# [STRESS] The run-time blend against the dense source (PSNR / SSIM table): data test, lavapipe.
if(TARGET ira_stress_gpu AND IRA_BUILD_DATA_TESTS)
  add_executable(ira_stress_gpu_data_tests gpu/stress_table_data_test.cpp)
  target_include_directories(ira_stress_gpu_data_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/render")
  target_link_libraries(ira_stress_gpu_data_tests PRIVATE ira::stress_gpu ira::stress ira::render ira_test_support GTest::gtest
                                                          ira_build_flags)
  gtest_discover_tests(ira_stress_gpu_data_tests WORKING_DIRECTORY "${CMAKE_BINARY_DIR}" TEST_PREFIX "stress/"
                       PROPERTIES LABELS data DISCOVERY_TIMEOUT 60)
endif()
