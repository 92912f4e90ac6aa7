# gui tests (label gui):
#  - widget tests on Qt's offscreen platform (no X needed): image conversion, camera
#    control from synthetic mouse events, re-rendering, the plot panel;
#  - workstation tests that drive the real main window in-process with QTest (offscreen;
#    the window comes from app/'s object library spinscape_app):
#    the study's compute panels, live runs, picking, the inspector, actions from a point;
#  - a smoke test that starts the real `spinscape gui` under `xvfb-run -a`, grabs the main
#    window to a PNG and checks it is not blank. A missing xvfb-run is a failure
#    (scripts/install-deps.sh installs xvfb and xauth).
# bench/bench_gui_*.cpp: Google Benchmark programs over the same real widgets.
find_package(Qt6 REQUIRED COMPONENTS Widgets Test)

file(GLOB gui_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(spinscape_gui_tests ${gui_test_sources})
target_include_directories(spinscape_gui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
target_link_libraries(spinscape_gui_tests PRIVATE
  spinscape::render_glx_shim ${SPINSCAPE_OSMESA_FIRST} ${SPINSCAPE_STUDIO_OBJECTS} spinscape::widgets spinscape::render spinscape::core
  Qt6::Test GTest::gtest spinscape_warnings)
set_target_properties(spinscape_gui_tests PROPERTIES ENABLE_EXPORTS ON)
target_include_directories(spinscape_gui_tests PRIVATE ${SPINSCAPE_TEST_PATHS_DIR})
add_dependencies(spinscape_gui_tests spinscape)
gtest_discover_tests(spinscape_gui_tests
  PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 180
  DISCOVERY_TIMEOUT 60)

if(SPINSCAPE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB gui_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_gui_*.cpp)
  foreach(source ${gui_bench_sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE spinscape::render_glx_shim ${SPINSCAPE_OSMESA_FIRST} ${SPINSCAPE_STUDIO_OBJECTS}
      Qt6::Test benchmark::benchmark spinscape_warnings)
    set_target_properties(${name} PROPERTIES ENABLE_EXPORTS ON)
    target_include_directories(${name} PRIVATE ${SPINSCAPE_TEST_PATHS_DIR})
  endforeach()
endif()
