# Benchmarks (issue 7), off by default (SIEVELAB_BUILD_BENCH). Four executables:
#   sievelab_bench_step   Google Benchmark of the step: particle-steps/s per scene, N, threads
#   sievelab_step_probe   one timed run in the peers' result-line format (bench/run_bench.sh)
#   sievelab_split_probe  what two cores pay for splitting contiguous arrays (no simulator)
#   sievelab_render_probe one frame of the bed off-screen, whole and by part (with the renderer)
add_library(sievelab_bench_scene STATIC bench_scene.cpp)
target_link_libraries(sievelab_bench_scene PUBLIC sievelab_core)
sievelab_target_defaults(sievelab_bench_scene)

add_executable(sievelab_step_probe step_probe.cpp)
target_link_libraries(sievelab_step_probe PRIVATE sievelab_bench_scene)
sievelab_target_defaults(sievelab_step_probe)

add_executable(sievelab_split_probe split_probe.cpp)
find_package(Threads REQUIRED)
target_link_libraries(sievelab_split_probe PRIVATE Threads::Threads)
target_include_directories(sievelab_split_probe PRIVATE ${PROJECT_SOURCE_DIR})
sievelab_target_defaults(sievelab_split_probe)
# it includes no Eigen and has none on its include path: no precompiled Eigen for it
set_target_properties(sievelab_split_probe PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)

if(TARGET sievelab_render)
  add_executable(sievelab_render_probe render_probe.cpp)
  target_link_libraries(sievelab_render_probe PRIVATE sievelab_bench_scene sievelab_render)
  target_include_directories(sievelab_render_probe SYSTEM PRIVATE ${SIEVELAB_CLI11_INCLUDE_DIR})
  sievelab_target_defaults(sievelab_render_probe)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(sievelab_bench_step step_bench.cpp)
  target_link_libraries(sievelab_bench_step PRIVATE sievelab_bench_scene benchmark::benchmark)
  sievelab_target_defaults(sievelab_bench_step)
  target_compile_definitions(sievelab_bench_step PRIVATE SIEVELAB_BENCH_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
else()
  message(STATUS "sievelab: Google Benchmark not found - no sievelab_bench_step")
endif()
