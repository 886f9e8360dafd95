find_package(benchmark REQUIRED)
add_executable(preisach_benchmark preisach_benchmark.cpp)
target_link_libraries(preisach_benchmark PRIVATE emusim::suitmodel benchmark::benchmark)
emusim_set_warnings(preisach_benchmark)
# Smoke run under CTest (checks it runs; times are read from a manual run, not asserted).
add_test(NAME bench.preisach_benchmark_runs COMMAND preisach_benchmark --benchmark_min_time=0.001)

if(TARGET emusim::tasks)
  add_executable(astronaut_simulation_benchmark astronaut_simulation_benchmark.cpp)
  target_link_libraries(astronaut_simulation_benchmark PRIVATE emusim::tasks benchmark::benchmark)
  emusim_set_warnings(astronaut_simulation_benchmark)
endif()
