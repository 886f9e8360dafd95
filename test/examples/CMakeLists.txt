# Every example runs under CTest.
add_test(NAME examples.elbow_hysteresis_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/elbow_hysteresis_example_test.sh
          $<TARGET_FILE:elbow_hysteresis_test> $<TARGET_FILE:hysteresis_trace>
          ${PROJECT_SOURCE_DIR}/examples/plot_elbow_hysteresis.py ${CMAKE_CURRENT_BINARY_DIR}/elbow)

if(TARGET spartan_payload)
  add_test(NAME examples.spartan_payload
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spartan_payload_example_test.sh
            $<TARGET_FILE:spartan_payload> ${CMAKE_CURRENT_BINARY_DIR}/spartan)
  # The sensitivity run: 26 variants x 4 conditions (about 45 s on 2 cores).
  add_test(NAME examples.spartan_payload_sensitivity
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spartan_sensitivity_test.sh
            $<TARGET_FILE:spartan_payload> ${CMAKE_CURRENT_BINARY_DIR}/spartan_sensitivity)
  set_tests_properties(examples.spartan_payload_sensitivity PROPERTIES LABELS long)
endif()
# The plotting script on a small synthetic fixture (copied: the script writes DIR/figures).
add_test(NAME examples.plot_spartan_payload_fixture
  COMMAND bash -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture' && cp -r '${PROJECT_SOURCE_DIR}/test/data/spartan_fixture' '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/examples/plot_spartan_payload.py' '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture' && test -s '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture/figures/figure_4_6_rigid_cumulative_work.png' && test -s '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture/figures/figure_suit_loops.png'")
# ... and with a column missing from rigid_suited/suit_joints.csv: exit 1, one `error:` line naming
# the column, and no figure drawn (every input is checked first).
add_test(NAME examples.plot_spartan_payload_fixture_missing_column
  COMMAND bash -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture_bad' && cp -r '${PROJECT_SOURCE_DIR}/test/data/spartan_fixture' '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture_bad' && sed -i 's/,r_elbow_hysteresis_torque_Nm,/,r_elbow_hysteresis_Nm,/' '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture_bad/rigid_suited/suit_joints.csv' && { /usr/bin/python3 '${PROJECT_SOURCE_DIR}/examples/plot_spartan_payload.py' '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture_bad' >/dev/null 2>'${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture_bad.err'; test $? -eq 1; } && test $(wc -l < '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture_bad.err') -eq 1 && grep -q '^error: .*suit_joints.csv: missing column(s) r_elbow_hysteresis_torque_Nm$' '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture_bad.err' && test ! -e '${CMAKE_CURRENT_BINARY_DIR}/spartan_fixture_bad/figures'")

# One executable runs any task file: the three shipped tasks, checked, and bad task files.
if(TARGET emusim_task)
  add_test(NAME examples.emusim_task_files
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/emusim_task_test.sh $<TARGET_FILE:emusim_task>
            ${PROJECT_SOURCE_DIR}/models ${CMAKE_CURRENT_BINARY_DIR}/emusim_task)
  # The shipped handwheel with its 40 s settle and replay: about 80 s, labelled long (the
  # sanitizer lane leaves it out; its code paths run there in tasks_tests' 1 s handwheel and in
  # the knob-direction runs of the test above).
  add_test(NAME examples.emusim_task_handwheel
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/emusim_task_test.sh $<TARGET_FILE:emusim_task>
            ${PROJECT_SOURCE_DIR}/models ${CMAKE_CURRENT_BINARY_DIR}/emusim_task_handwheel handwheel)
  set_tests_properties(examples.emusim_task_handwheel PROPERTIES LABELS long)
endif()

# The Spartan study on the task framework gives the numbers it gave before the framework
# (summary.csv of commit 1da23ec, the last before it) to 1e-9 of each column's scale. Measured
# when the framework landed: identical, 0 difference; 1e-9 leaves room for another CPU's libm.
# Since issue 20 the split minimises the active torques by default (the net columns then move by
# up to 2.3e-3 of their scale); the old rule, --split-minimises net, must still give these numbers.
if(TARGET spartan_payload)
  add_test(NAME examples.spartan_payload_same_numbers_as_before_the_framework
    COMMAND bash -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/spartan_golden' && '$<TARGET_FILE:spartan_payload>' --output '${CMAKE_CURRENT_BINARY_DIR}/spartan_golden' --no-figures --split-minimises net > /dev/null && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/compare_csv.py' '${PROJECT_SOURCE_DIR}/test/data/spartan_golden/summary_1da23ec.csv' '${CMAKE_CURRENT_BINARY_DIR}/spartan_golden/summary.csv' 1e-9 start=equilibrium")
endif()

# Issue 20: a body relaxing under its passive joints alone (the payload held by a fixture) costs
# no active work; held by the hands it does; from equilibrium nothing moves.
if(TARGET emusim_task)
  add_test(NAME examples.relaxation_costs_no_active_work
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/relaxation_test.sh $<TARGET_FILE:emusim_task> ${PROJECT_SOURCE_DIR}/models
            ${CMAKE_CURRENT_BINARY_DIR}/relaxation)
endif()

# Issue 20: the module task's wrist work is an artefact of the split's equal weights (strength
# weights remove it); bad strength tables are refused.
if(TARGET emusim_task)
  add_test(NAME examples.split_weights_module_wrist
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/split_weights_test.sh $<TARGET_FILE:emusim_task> ${PROJECT_SOURCE_DIR}/models
            ${CMAKE_CURRENT_BINARY_DIR}/split_weights)
endif()

# inverse_dynamics --suit on the Spartan task's own recorded motion: the suit moments equal the
# task's suit torques; bad input is rejected.
if(TARGET emusim_task AND TARGET inverse_dynamics)
  add_test(NAME examples.inverse_dynamics_suit_cost_of_a_task_motion
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/inverse_dynamics_suit_test.sh $<TARGET_FILE:emusim_task>
            $<TARGET_FILE:inverse_dynamics> ${PROJECT_SOURCE_DIR}/models ${CMAKE_CURRENT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/inverse_dynamics_suit)
endif()

# The README's worked example: identify a suit joint from the shipped dynamometer sample, then
# the suit's cost of the shipped sample motion with it.
# The console summaries of emusim_task and inverse_dynamics against the CSVs they wrote (the
# rounding rule of ConsoleTable.h), the progress lines off a terminal, and the suit cost's zeros.
if(TARGET emusim_task AND TARGET inverse_dynamics)
  add_test(NAME examples.console_summaries_equal_their_csvs
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/console_summary_test.sh $<TARGET_FILE:emusim_task>
            $<TARGET_FILE:inverse_dynamics> ${PROJECT_SOURCE_DIR}/models ${CMAKE_CURRENT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/console_summary)
endif()

if(TARGET identify_suit_joint AND TARGET inverse_dynamics)
  add_test(NAME examples.suit_cost_worked_example
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/suit_cost_worked_example_test.sh $<TARGET_FILE:identify_suit_joint>
            $<TARGET_FILE:inverse_dynamics> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/suit_cost_worked_example)
endif()


emusim_time_limits_here()
