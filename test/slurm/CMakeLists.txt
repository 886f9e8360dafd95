# The Slurm engine of emusim_sweep against a real single-node cluster, started and stopped by the
# test script (slurm_cluster.sh; Debian's slurm-wlm and munge, root). Label slurm.
add_test(NAME sweep.slurm_engine_equals_local_and_resumes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm_test.sh $<TARGET_FILE:emusim_sweep>
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_slurm)
# One cluster at a time (fixed ports), and long enough for the array waits.
set_tests_properties(sweep.slurm_engine_equals_local_and_resumes PROPERTIES LABELS slurm RUN_SERIAL ON)

# Issue 20: the break-point search's rounds as job arrays, waiting and resumed after --no-wait.
add_test(NAME sweep.breakpoints_slurm_equal_local_and_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/breakpoints_slurm_test.sh $<TARGET_FILE:emusim_sweep>
          ${CMAKE_CURRENT_BINARY_DIR}/breakpoints_slurm)
set_tests_properties(sweep.breakpoints_slurm_equal_local_and_resume PROPERTIES LABELS slurm RUN_SERIAL ON)

# Issue 21: a plugin's sweep as a job array, every array task loading the plugin; the plugin is
# the example's, built against the installed package by the plugin.* fixture (test/plugin).
add_test(NAME sweep.plugin_sweep_on_slurm_equals_local
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_slurm_test.sh
          ${PROJECT_BINARY_DIR}/test/plugin/install-prefix/${CMAKE_INSTALL_BINDIR}/emusim_sweep
          ${PROJECT_BINARY_DIR}/test/plugin/build-plugin/libemusim_tether_reel.so
          ${PROJECT_SOURCE_DIR}/examples/plugin/tether_reel.csv ${CMAKE_CURRENT_BINARY_DIR}/plugin_slurm)
set_tests_properties(sweep.plugin_sweep_on_slurm_equals_local PROPERTIES LABELS slurm RUN_SERIAL ON
  FIXTURES_REQUIRED emusim_plugin_example)

emusim_time_limits_here()
