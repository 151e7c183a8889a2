# Google Benchmark programs, one per library concern: bench_<topic>.cpp -> build/bin/bench_<topic>.
# `cmake --build build --target bench` runs them all and writes build/bench/<topic>.json.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
set(bench_runs)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${name}.cmake)  # this benchmark's library links
  endif()
  list(APPEND bench_runs COMMAND $<TARGET_FILE:${name}> --benchmark_out=${CMAKE_BINARY_DIR}/bench/${name}.json
                                 --benchmark_out_format=json)
endforeach()
add_custom_target(bench
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bench
  ${bench_runs}
  USES_TERMINAL
  COMMENT "Running the benchmarks; results in ${CMAKE_BINARY_DIR}/bench/")
