find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest program per layer; files are globbed so areas do not collide.
function(spinscape_add_test_program name label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main spinscape_warnings)
  target_compile_definitions(${name} PRIVATE
    SPINSCAPE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SPINSCAPE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

spinscape_add_test_program(spinscape_core_tests core spinscape::core)

if(NOT SPINSCAPE_CORE_ONLY)
  add_subdirectory(render)
  add_subdirectory(cli)
  add_subdirectory(gui)
endif()

if(SPINSCAPE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
