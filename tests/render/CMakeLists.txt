# render tests: headless (DISPLAY unset), through the same OSMesa path the GUI uses.
file(GLOB render_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(spinscape_render_tests ${render_test_sources})
target_link_libraries(spinscape_render_tests PRIVATE
  spinscape::render_glx_shim spinscape::render GTest::gtest GTest::gtest_main spinscape_warnings)
# The GLX shim's symbols must be exported from the executable (headless-rendering.md, fact 3).
set_target_properties(spinscape_render_tests PROPERTIES ENABLE_EXPORTS ON)
target_include_directories(spinscape_render_tests PRIVATE ${SPINSCAPE_TEST_PATHS_DIR})
gtest_discover_tests(spinscape_render_tests
  PROPERTIES LABELS render ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:"
  DISCOVERY_TIMEOUT 60)

if(SPINSCAPE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
