# widgets: Qt 6 widgets over render/ (image view with camera control) and QCustomPlot.
# QCustomPlot's package links Qt6::PrintSupport without finding it itself.
find_package(Qt6 REQUIRED COMPONENTS Widgets PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)

file(GLOB SPINSCAPE_WIDGETS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/include/spinscape/widgets/*.h)
add_library(spinscape_widgets STATIC ${SPINSCAPE_WIDGETS_SOURCES})
add_library(spinscape::widgets ALIAS spinscape_widgets)
target_include_directories(spinscape_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(spinscape_widgets
  PUBLIC spinscape::render Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6
  PRIVATE spinscape_warnings)
set_target_properties(spinscape_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
