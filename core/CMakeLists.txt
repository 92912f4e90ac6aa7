# core: the numerical library. C++ standard library, Eigen, nlohmann-json, muparser, tinyxml2 only;
# never Qt or VTK, so batch jobs and bindings can use it alone.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
# JSBSim and DAVE-ML import (core/src/import): an XML parser that keeps line numbers.
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)

# Sources are globbed so each area (dynamics, aero, continuation, simulation, io)
# can add files without editing a shared list.
file(GLOB_RECURSE SPINSCAPE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(spinscape_core STATIC ${SPINSCAPE_CORE_SOURCES})
add_library(spinscape::core ALIAS spinscape_core)
target_include_directories(spinscape_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(spinscape_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::MUPARSER tinyxml2::tinyxml2 spinscape_warnings)
# Resources are looked up relative to the executable (share/spinscape/resources above it):
# a relative path, the same in every checkout and prefix, so ccache objects are shared and
# an installed tree can be moved.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/io/ResourceDir.cpp PROPERTIES
  COMPILE_DEFINITIONS SPINSCAPE_RESOURCE_SUBDIR="${SPINSCAPE_RESOURCE_SUBDIR}")
set_target_properties(spinscape_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
