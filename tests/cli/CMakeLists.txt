# cli tests: run the real `spinscape` binary as a user would, headless (DISPLAY unset).
# Every tests/cli/*.cpp joins the one program spinscape_cli_tests, so other commands' tests
# are added by dropping a file here. Helpers: ProcessRunner.h (run and capture), and the
# SPINSCAPE_EXE define (absolute path of the built binary).
file(GLOB cli_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(spinscape_cli_tests ${cli_test_sources})
target_include_directories(spinscape_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# render is linked only for readPng (decoding check of written files); the shim keeps any
# rendering helper usable here too.
target_link_libraries(spinscape_cli_tests PRIVATE
  spinscape::render_glx_shim spinscape::render spinscape::core
  GTest::gtest GTest::gtest_main spinscape_warnings)
set_target_properties(spinscape_cli_tests PROPERTIES ENABLE_EXPORTS ON)
target_include_directories(spinscape_cli_tests PRIVATE ${SPINSCAPE_TEST_PATHS_DIR})
# The studio (a dependency of spinscape) and the man page: test_install.cpp installs the tree.
add_dependencies(spinscape_cli_tests spinscape spinscape_man_page)
if(SPINSCAPE_MPI)  # the mpirun tests of test_mpi_grid.cpp
  target_compile_definitions(spinscape_cli_tests PRIVATE SPINSCAPE_TEST_MPI=1)
endif()
gtest_discover_tests(spinscape_cli_tests
  PROPERTIES LABELS cli ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:"
  DISCOVERY_TIMEOUT 60)
