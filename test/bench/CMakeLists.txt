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

# The inverse-dynamics benchmark (cmake/benchmark_inverse_dynamics.sh): its input generator, and
# the DART comparator where DART is installed.
if(TARGET emusim::humanmodel)
  add_executable(generate_kinematics generate_kinematics.cpp)
  target_link_libraries(generate_kinematics PRIVATE emusim::humanmodel)
  emusim_set_warnings(generate_kinematics)
endif()
add_subdirectory(dart_inverse_dynamics)

# The Python package against the tools (python/bench/python_vs_tools.py, a timed run read by hand):
# a smoke run on small inputs, so the script keeps working.
if(EMUSIM_PYTHON_MODULE)
  add_test(NAME bench.python_vs_tools_runs
    COMMAND ${EMUSIM_PYTHON} ${PROJECT_SOURCE_DIR}/python/bench/python_vs_tools.py ${PROJECT_BINARY_DIR}/bin
      --angles 1000 --repeat 1)
  set_tests_properties(bench.python_vs_tools_runs PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()

emusim_time_limits_here()
