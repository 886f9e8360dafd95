# Every test's time limit (issue 25): a diverging simulation or a runaway loop fails in about a
# minute instead of hanging the suite. One table, one line per test (a Catch2 executable stands
# for each of its cases):  "name|measured_s|limit_s".
#
# measured_s: the test's wall time in the suite (ctest -j2, the slowest case for a Catch2
#   executable), on the 2-core machine of 2026-12-23 with other builds running beside it: so
#   these are times under load, not best cases.
# limit_s: four times the measured time, rounded up, and at least 30 s (process start-up, the
#   Python figures' matplotlib import and the machine's noise take seconds on their own).
# EMUSIM_TEST_TIME_SCALE multiplies every limit: the sanitizer lane (cmake/sanitize.sh) sets 10,
#   ASan and UBSan making the simulations 5 to 10 times slower (the handwheel example: 72 s, and
#   over 600 s under them).
# A test that has no line here is a configure error (emusim_time_limits_here), so no test can be
# added without a limit.
set(EMUSIM_TEST_TIME_SCALE 1 CACHE STRING "Factor on every test's time limit (10 in the sanitizer lane)")

set(EMUSIM_TIME_LIMITS
  # Catch2 executables (per case)
  "foundation_tests|0.1|30"
  "suitmodel_tests|0.4|30"
  "suitjoint_tests|3.1|30"
  "humanmodel_test|0.5|30"
  "tasks_tests|18.6|90"
  "sweep_tests|4.5|30"
  "spartan_tests|21.9|90"
  "replay_tests|0.2|30"
  "sweep_slurm_script_tests|0.1|30"
  "hardening_tests|0.4|30"
  "input_messages_tests|0.1|30"
  "replay_page_tests|0.1|30"
  # foundation
  "foundation.simbody_code_built_as_Release_runs|0.1|30"
  "foundation.simbody_code_built_as_Debug_runs|0.1|30"
  "foundation.simbody_code_built_as_RelWithDebInfo_runs|0.1|30"
  "foundation.install_tree_consumer_builds_and_runs|19.8|120"
  "foundation.readme_snippets_match_their_files|0.2|30"
  "foundation.every_test_has_a_time_limit|0.3|30"
  "foundation.scripts_run_with_the_configured_python|12|60"
  "foundation.every_script_answers_help|6|30"
  # a fresh copy: the Quick start's build and study run, then the rest of the install set
  "foundation.install_after_quickstart_run|344|1400"
  # suitmodel
  "suitmodel.hysteresis_trace_cli|0.8|30"
  "suitmodel.identify_suit_joint_cli|5.3|30"
  # replay page (issue 24): headless chromium with software WebGL (SwiftShader); the video: 12 frames, ffmpeg
  "replay.page_in_headless_chromium|20|80"
  "replay.video_mp4|26|104"
  "replay.real_task_page_in_headless_chromium|20|80"
  # humanmodel
  "humanmodel: inverse_dynamics tool writes the storage file for a .mot in degrees|0.1|30"
  "humanmodel: inverse_dynamics tool runs the suited astronaut|0.1|30"
  "humanmodel: inverse_dynamics tool rejects a kinematics file without a coordinate|0.1|30"
  "humanmodel: inverse_dynamics tool rejects a bad URDF|0.1|30"
  "humanmodel: inverse_dynamics tool rejects a malformed --gravity|0.1|30"
  "humanmodel: inverse-dynamics benchmark runs|0.3|30"
  "humanmodel: generator reproduces the committed model files and check_urdf accepts them|0.5|30"
  # tasks
  "tasks.settle_rule_of_the_shipped_tasks|147|600"
  "tasks.spartan_task_on_the_shipped_astronauts|15|90"
  # examples
  "examples.elbow_hysteresis_test|3.3|30"
  "examples.spartan_payload|46|184"
  "examples.relaxation_costs_no_active_work|13|52"
  "examples.split_weights_module_wrist|5.1|30"
  "examples.spartan_payload_sensitivity|58|240"
  "examples.plot_spartan_payload_fixture|1.2|30"
  "examples.plot_spartan_payload_fixture_missing_column|0.1|30"
  "examples.emusim_task_files|56|240"
  "examples.emusim_task_handwheel|103|420"
  "examples.spartan_payload_same_numbers_as_before_the_framework|6.7|30"
  "examples.inverse_dynamics_suit_cost_of_a_task_motion|5.0|30"
  "examples.console_summaries_equal_their_csvs|11|45"
  "examples.suit_cost_worked_example|1.5|30"
  # sweep
  "sweep.local_engine_resume_failures_hooks|18|80"
  "sweep.bad_sweep_files_rejected_nothing_written|0.7|30"
  "sweep.damaged_runs_redone_and_one_process_per_folder|16|70"
  "sweep.shipped_workspace_map_and_sensitivity|133|540"
  "sweep.slurm_engine_equals_local_and_resumes|135|540"
  "sweep.identical_conditions_reused_equal_their_own_runs|5.0|30"
  "sweep.breakpoints_agree_with_direct_runs|45|180"
  "sweep.breakpoints_slurm_equal_local_and_resume|45|180"
  "sweep.plugin_sweep_on_slurm_equals_local|18|180"
  "sweep.plot_one_parameter_sweep|22|90"
  # plugin (examples/plugin against the installed package)
  "plugin.example_builds_against_the_installed_package|19.2|80"
  "plugin.emusim_task_and_the_direct_program_agree|4.5|30"
  "plugin.task_types_lists_the_plugin_type|0.1|30"
  "plugin.task_file_without_the_plugin_names_the_unknown_type|0.1|30"
  "plugin.plugin_path_folder_instead_of_the_option|1.1|30"
  # skipped until emusim_sweep has --plugin (0.1 s); the time is an estimate: 8 task runs of about 2 s on 2 threads
  "plugin.sweep_varies_the_plugin_parameter|10|40"
  # fuzz replays and the benchmark smoke run
  "fuzz.csv_table: seeds and regression inputs replay cleanly|0.1|30"
  "fuzz.major_loop: seeds and regression inputs replay cleanly|0.1|30"
  "fuzz.reversal_curves: seeds and regression inputs replay cleanly|0.1|30"
  "fuzz.storage: seeds and regression inputs replay cleanly|0.1|30"
  "fuzz.suit_definition: seeds and regression inputs replay cleanly|0.1|30"
  "fuzz.urdf: seeds and regression inputs replay cleanly|0.1|30"
  "fuzz.dynamometer: seeds and regression inputs replay cleanly|0.1|30"
  "fuzz.task_file: seeds and regression inputs replay cleanly|0.1|30"
  "bench.preisach_benchmark_runs|0.1|30"
  "bench.python_vs_tools_runs|1.3|30"
  # tools: every program's command line (ctest -j2 of the whole quick suite, 2026-12-24)
  "command_line_tests|0.1|30"
  "tools.emusim_task_command_line|2.4|30"
  "tools.inverse_dynamics_command_line|3.2|30"
  "tools.emusim_sweep_command_line|5.5|30"
  "tools.identify_suit_joint_command_line|3.3|30"
  "tools.hysteresis_trace_command_line|1.9|30"
  "tools.spartan_payload_command_line|3.6|30"
  "tools.elbow_hysteresis_test_command_line|0.8|30"
  "tools.mistyped_shipped_name_lists_the_shipped_names|1.5|30"
  "tools.emusim_sweep_target_is_the_program|0.1|30"
  # replay (test/replay: a tool's --replay-page on a short real run, the glTF-Validator on its files;
  # measured in the quick suite at ctest -j2, load average 6-8, with the validator installed; the
  # first run's `npm ci` adds about 3 s)
  "replay.handwheel_glb_is_valid_and_where_the_run_was|4.8|30"
  "replay.spartan_payload_glb_is_valid_and_where_the_run_was|7.0|30"
  "replay.hubble_module_extraction_glb_is_valid_and_where_the_run_was|6.2|30"
  "replay.inverse_dynamics_glb_is_valid_and_where_the_run_was|4.1|30"
  "replay.spartan_study_glb_is_valid_and_where_the_run_was|11.6|48"
  # docs (test/docs: links, the README's length, the command blocks run as written)
  "docs.links_hold|0.5|30"
  "docs.link_checker_fails_on_a_broken_link|0.5|30"
  "docs.readme_at_most_250_lines|0.3|30"
  "docs.command_checks_fail_on_the_fixture|1.7|30"
  "docs.commands_run_by_tests|0.8|30"
  "docs.run.tool_help|1.3|30"
  "docs.run.guide_task_types|0.8|30"
  "docs.run.readme_task|21.5|90"
  "docs.run.suit_cost|7.7|31"
  "docs.run.python|10.9|45"
  # docs.run.sweeps measured at load average 8-12 on the 2 cores (other sessions' builds), about 4x
  # its idle time (the map took 225 s there against 52 s idle). The other two at load average 2-4.
  "docs.run.sweeps|297|1200"
  "docs.run.break_points|101|420"
  "docs.run.spartan_results|57|240"
  # python (test/python: the module against the tools; python.skipped without the module).
  # Measured 2026-12-24 with ctest -j2 -R python at load average 7-11 (other sessions' builds);
  # idle they take a third of that (python.interrupts 12 s, python.notebook 6 s); the largest of
  # two such runs.
  "python.skipped|0.1|30"
  "python.suit_joint|1.9|30"
  "python.tasks|18.4|80"
  "python.inverse_dynamics|3.8|30"
  "python.sweeps|6.4|30"
  "python.errors|2.7|30"
  "python.interrupts|48|200"
  "python.notebook|22.4|90"
)

# The scaled limit of test (or Catch2 executable) `name` in `out`; a configure error if it has none.
function(emusim_time_limit name out)
  foreach(entry IN LISTS EMUSIM_TIME_LIMITS)
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 entryName)
    if(entryName STREQUAL name)
      list(GET parts 2 limit)
      math(EXPR scaled "${limit} * ${EMUSIM_TEST_TIME_SCALE}")
      set(${out} ${scaled} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "test '${name}' has no time limit: add a line to test/TimeLimits.cmake "
                      "(its measured time and four times it, at least 30 s)")
endfunction()

# Sets the limit of every test added in the calling directory (call it at the directory's end).
function(emusim_time_limits_here)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS tests)
    emusim_time_limit("${t}" limit)
    set_tests_properties("${t}" PROPERTIES TIMEOUT ${limit})
  endforeach()
endfunction()
