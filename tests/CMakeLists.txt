find_package(GTest REQUIRED)
include(GoogleTest)

# Paths tests need live in one generated header (SpinscapeTestPaths.h), included only by the
# files that use them: compile lines stay free of absolute paths, so ccache objects are
# shared between checkouts.
set(SPINSCAPE_TEST_PATHS_DIR ${CMAKE_BINARY_DIR}/generated)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/SpinscapeTestPaths.h.in
               ${SPINSCAPE_TEST_PATHS_DIR}/SpinscapeTestPaths.h @ONLY)
# Test support headers shared by every layer's tests sit beside it.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/support/ScratchFolder.h
               ${SPINSCAPE_TEST_PATHS_DIR}/ScratchFolder.h COPYONLY)

# One GoogleTest program per layer; files are globbed so areas do not collide.
function(spinscape_add_test_program name label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main spinscape_warnings)
  target_include_directories(${name} PRIVATE ${SPINSCAPE_TEST_PATHS_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

# core: tests/core/*.cpp, plus one program per area folder (tests/core/<area>/*.cpp).
spinscape_add_test_program(spinscape_core_tests core spinscape::core)
file(GLOB core_areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/core
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*)
foreach(area ${core_areas})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/core/${area})
    file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/${area}/*.cpp)
    if(area_sources)
      add_executable(spinscape_core_${area}_tests ${area_sources})
      target_link_libraries(spinscape_core_${area}_tests PRIVATE spinscape::core
        GTest::gtest GTest::gtest_main spinscape_warnings)
      target_include_directories(spinscape_core_${area}_tests PRIVATE ${SPINSCAPE_TEST_PATHS_DIR})
      gtest_discover_tests(spinscape_core_${area}_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()

if(NOT SPINSCAPE_CORE_ONLY)
  foreach(layer render cli gui)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
      add_subdirectory(${layer})
    endif()
  endforeach()
endif()

if(SPINSCAPE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
