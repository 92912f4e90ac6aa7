find_package(benchmark REQUIRED)
# Each bench_*.cpp is its own Google Benchmark program; run them with scripts/bench.sh.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE spinscape::core benchmark::benchmark benchmark::benchmark_main spinscape_warnings)
  target_include_directories(${name} PRIVATE ${SPINSCAPE_TEST_PATHS_DIR})
endforeach()
