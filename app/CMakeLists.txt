# spinscape: the GUI workstation and the headless command line in one program.
find_package(Qt6 REQUIRED COMPONENTS Widgets)
file(GLOB_RECURSE SPINSCAPE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SPINSCAPE_APP_SOURCES EXCLUDE REGEX "/app/main\\.cpp$")
# Everything but main() as an object library, so the gui tests and benchmarks construct the
# real MainWindow from the same objects. Commands register themselves from static objects
# in their own files: object files (not a static library) keep every one of them.
add_library(spinscape_app OBJECT ${SPINSCAPE_APP_SOURCES})
target_include_directories(spinscape_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spinscape_app PUBLIC
  spinscape::widgets spinscape::render spinscape::core Qt6::Widgets PRIVATE spinscape_warnings)
# Programs linking spinscape_app name OSMesa right after the shim: through the object
# library, Qt6::Widgets' libOpenGL would otherwise come first on the link line (fact 4).
set(SPINSCAPE_OSMESA_FIRST OSMesa CACHE INTERNAL "libOSMesa ahead of libOpenGL")
set_target_properties(spinscape_app PROPERTIES AUTOMOC ON)
add_executable(spinscape ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# render_glx_shim is compiled into the executable and exported (ENABLE_EXPORTS, i.e.
# -rdynamic) so VTK's GLEW finds its GLX answers (docs/headless-rendering.md, fact 3).
# The shim comes first: it carries libOSMesa, which must precede glvnd's libOpenGL (pulled
# in by Qt and VTK) so GL 1.1 calls bind to OSMesa (fact 4; check with LD_DEBUG=bindings).
target_link_libraries(spinscape PRIVATE
  spinscape::render_glx_shim ${SPINSCAPE_OSMESA_FIRST} spinscape_app spinscape::widgets spinscape::render spinscape::core
  Qt6::Widgets spinscape_warnings)
set_target_properties(spinscape PROPERTIES
  ENABLE_EXPORTS ON RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
