# emusim::sweep: sweep-file expansion and rejection (Catch2), the reach agreement of the workspace
# map's grid, and the tool end to end (shell: engines, resume after a kill, failed runs, hooks).
emusim_add_test(sweep_tests SOURCES sweep_plan_test.cpp sweep_reach_test.cpp sweep_run_analysis_test.cpp sweep_text_test.cpp
  DEPENDS emusim::sweep)
emusim_add_test(sweep_slurm_script_tests SOURCES slurm_script_test.cpp DEPENDS emusim::sweep)

add_test(NAME sweep.local_engine_resume_failures_hooks
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_engine_test.sh $<TARGET_FILE:emusim_sweep>
          $<TARGET_FILE:emusim_task> ${CMAKE_CURRENT_BINARY_DIR}/engine)
add_test(NAME sweep.bad_sweep_files_rejected_nothing_written
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_sweep_files_test.sh $<TARGET_FILE:emusim_sweep>
          ${CMAKE_CURRENT_BINARY_DIR}/bad)

# The shipped sweeps in full (the workspace map: 25 runs x 4 conditions; the sensitivity sweep:
# 21 runs x 4), with their figures: minutes on 2 cores, so labelled long.
add_test(NAME sweep.shipped_workspace_map_and_sensitivity
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shipped_sweeps_test.sh $<TARGET_FILE:emusim_sweep>
          ${PROJECT_SOURCE_DIR}/sweep/tools/plot_sweep.py ${CMAKE_CURRENT_BINARY_DIR}/shipped)
set_tests_properties(sweep.shipped_workspace_map_and_sensitivity PROPERTIES LABELS long)

# Throughput with 2 jobs vs 1 and the sweep's overhead per run are measured by
# test/sweep/measure_sweep.sh (README, Sweeps), not under CTest: timings on shared cores are
# not a test.

# Issue 19: damaged run folders found and redone, one process per sweep folder, a run folder
# that cannot be replaced.
add_test(NAME sweep.damaged_runs_redone_and_one_process_per_folder
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_damaged_runs_test.sh $<TARGET_FILE:emusim_sweep>
          ${CMAKE_CURRENT_BINARY_DIR}/damaged)

# Issue 20: a sweep simulates conditions with the same effective inputs once (the unsuited
# conditions of a suit-only change), checked against runs of their own.
add_test(NAME sweep.identical_conditions_reused_equal_their_own_runs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_reuse_test.sh $<TARGET_FILE:emusim_sweep>
          ${CMAKE_CURRENT_BINARY_DIR}/reuse)

# Issue 20: break points (emusim_sweep --breakpoints) agree with direct runs just inside and just
# outside each reported bound, for at least three findings; the search resumes; the figure.
# 45 s on 2 cores, so labelled long.
add_test(NAME sweep.breakpoints_agree_with_direct_runs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/breakpoints_agree_test.sh $<TARGET_FILE:emusim_sweep>
          ${PROJECT_SOURCE_DIR}/sweep/tools/plot_breakpoints.py ${CMAKE_CURRENT_BINARY_DIR}/breakpoints_agree)
set_tests_properties(sweep.breakpoints_agree_with_direct_runs PROPERTIES LABELS long)

# Issue 22: plot_sweep.py draws a one-parameter sweep (lines per condition, the premium beside),
# and a folder with nothing to draw leaves no figures/ folder.
add_test(NAME sweep.plot_one_parameter_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot_one_parameter_sweep_test.sh $<TARGET_FILE:emusim_sweep>
          ${PROJECT_SOURCE_DIR}/sweep/tools/plot_sweep.py ${CMAKE_CURRENT_BINARY_DIR}/plot_one)

emusim_time_limits_here()
