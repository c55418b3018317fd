# Benchmarks print numbers; they are never timed tests. Each *_bench.cpp is one Google Benchmark
# executable; `cmake --build BUILD --target bench` builds them all.
find_package(benchmark REQUIRED)
add_custom_target(bench)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source IN LISTS BENCH_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE cli hosts benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  add_dependencies(bench ${name})
endforeach()
# vertex_order_bench measures ACMR with meshoptimizer's analyser itself.
target_link_libraries(vertex_order_bench PRIVATE meshoptimizer::meshoptimizer)
# The load's anchor (reading the file and copying it once) is a plain program: its figure is a process.
add_executable(read_copy_anchor read_copy_anchor.cpp)
target_link_libraries(read_copy_anchor PRIVATE fileio)
set_target_properties(read_copy_anchor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_dependencies(bench read_copy_anchor)
