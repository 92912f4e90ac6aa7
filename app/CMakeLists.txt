# spinscape: the GUI workstation and the headless command line in one program.
find_package(Qt6 REQUIRED COMPONENTS Widgets)
file(GLOB_RECURSE SPINSCAPE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(spinscape ${SPINSCAPE_APP_SOURCES})
target_include_directories(spinscape PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spinscape PRIVATE spinscape::core spinscape_warnings)
# Commands register themselves from static objects in their own files; the sources are
# compiled into the executable itself so none is dropped by the linker.
set_target_properties(spinscape PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
