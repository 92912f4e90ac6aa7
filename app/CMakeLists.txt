# spinscape: the GUI workstation and the headless command line in one program.
find_package(Qt6 REQUIRED COMPONENTS Widgets)
file(GLOB_RECURSE SPINSCAPE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The MPI runner of the grid commands is a library of its own, so only its file sees mpi.h
# and the other sources keep the compile lines (and ccache objects) of a build without MPI.
list(FILTER SPINSCAPE_APP_SOURCES EXCLUDE REGEX "/cli/grid/Mpi[^/]*[.]cpp$")
add_executable(spinscape ${SPINSCAPE_APP_SOURCES})
target_include_directories(spinscape PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(SPINSCAPE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(spinscape_mpi_grid STATIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/grid/MpiGrid.cpp)
  target_include_directories(spinscape_mpi_grid PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(spinscape_mpi_grid PRIVATE spinscape::core MPI::MPI_CXX spinscape_warnings)
  target_link_libraries(spinscape PRIVATE spinscape_mpi_grid)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cli/grid/GridRun.cpp
                              PROPERTIES COMPILE_DEFINITIONS SPINSCAPE_HAVE_MPI=1)
endif()
# render_glx_shim is compiled into the executable and exported (ENABLE_EXPORTS, i.e.
# -rdynamic) so VTK's GLEW finds its GLX answers (docs/headless-rendering.md, fact 3).
# The shim comes first: it carries libOSMesa, which must precede glvnd's libOpenGL (pulled
# in by Qt and VTK) so GL 1.1 calls bind to OSMesa (fact 4; check with LD_DEBUG=bindings).
target_link_libraries(spinscape PRIVATE
  spinscape::render_glx_shim spinscape::widgets spinscape::render spinscape::core
  Qt6::Widgets spinscape_warnings)
# Commands register themselves from static objects in their own files; the sources are
# compiled into the executable itself so none is dropped by the linker.
set_target_properties(spinscape PROPERTIES
  AUTOMOC ON ENABLE_EXPORTS ON RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
