# spinscape: the GUI workstation and the headless command line in one program.
find_package(Qt6 REQUIRED COMPONENTS Widgets)
file(GLOB_RECURSE SPINSCAPE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(spinscape ${SPINSCAPE_APP_SOURCES})
target_include_directories(spinscape PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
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
