cmake_minimum_required(VERSION 3.22)
# C is enabled because Debian's VTK package references MPI::MPI_C (docs/headless-rendering.md).
project(Spinscape VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPINSCAPE_CORE_ONLY "Build and test only core/ (needs Eigen, nlohmann-json, muparser, tinyxml2)" OFF)
option(SPINSCAPE_WERROR "Treat compiler warnings as errors" OFF)
option(SPINSCAPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPINSCAPE_BUILD_TESTS "Build the test suite" ON)
option(SPINSCAPE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Grid commands (basin, map --counts) under mpirun/srun with Debian's Open MPI (docs/mpi.md).
option(SPINSCAPE_MPI "Build the MPI runner of the grid commands" OFF)

# ccache, when present, lets several build folders of one tree share object files.
find_program(SPINSCAPE_CCACHE ccache)
if(SPINSCAPE_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER ${SPINSCAPE_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SPINSCAPE_CCACHE})
endif()

add_library(spinscape_warnings INTERFACE)
# Aggregates such as Variable are brace-initialised with their leading fields only, by design.
target_compile_options(spinscape_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(SPINSCAPE_WERROR)
  target_compile_options(spinscape_warnings INTERFACE -Werror)
endif()
if(SPINSCAPE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Resources are found relative to the executables (core/src/io/ResourceDir.cpp), never by
# a compiled-in path: <prefix>/share/spinscape/resources. The build tree has the installed
# shape, its share/spinscape/resources a link to the source's resources/ (which tests use
# directly through SpinscapeTestPaths.h).
include(GNUInstallDirs)
foreach(dir BINDIR LIBEXECDIR DATADIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
    message(FATAL_ERROR "CMAKE_INSTALL_${dir} must be relative: the installed tree is relocatable")
  endif()
endforeach()
set(SPINSCAPE_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")
set(SPINSCAPE_RESOURCE_SUBDIR "${CMAKE_INSTALL_DATADIR}/spinscape/resources")
set(SPINSCAPE_STUDIO_DIR "${CMAKE_INSTALL_LIBEXECDIR}/spinscape")  # spinscape-studio (app/)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/spinscape)
file(CREATE_LINK ${SPINSCAPE_RESOURCE_DIR} ${CMAKE_BINARY_DIR}/${SPINSCAPE_RESOURCE_SUBDIR} SYMBOLIC)

add_subdirectory(core)
if(NOT SPINSCAPE_CORE_ONLY)
  add_subdirectory(render)
  add_subdirectory(widgets)
  add_subdirectory(app)
  include(cmake/SpinscapeInstall.cmake)
endif()

if(SPINSCAPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
