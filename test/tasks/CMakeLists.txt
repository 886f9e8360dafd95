emusim_add_test(tasks_tests SOURCES astronaut_test.cpp payload_task_test.cpp joint_work_test.cpp static_equilibrium_test.cpp
  constrained_id_test.cpp task_runner_test.cpp
  motion_inverse_dynamics_test.cpp posture_validity_test.cpp energy_balance_test.cpp work_split_test.cpp
  task_type_registry_test.cpp task_plugin_loader_test.cpp
  DEPENDS emusim::tasks)

# The plugin loader's test plugins (task_plugin_loader_test.cpp): built here, never installed,
# one folder of them (EMUSIM_PLUGIN_PATH may name it). good: loads; no_symbols: a shared library
# that is no plugin; other_version: the plugin symbols written by hand with another version;
# duplicate: registers payload_translation, a shipped name; empty: registers no type.
foreach(plugin good no_symbols other_version duplicate empty)
  add_library(test_plugin_${plugin} MODULE plugins/${plugin}_plugin.cpp)
  set_target_properties(test_plugin_${plugin} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
  if(NOT plugin STREQUAL "no_symbols")
    target_link_libraries(test_plugin_${plugin} PRIVATE emusim::tasks)
  endif()
  emusim_set_warnings(test_plugin_${plugin})
  string(TOUPPER ${plugin} name)
  target_compile_definitions(tasks_tests PRIVATE EMUSIM_TEST_PLUGIN_${name}="$<TARGET_FILE:test_plugin_${plugin}>")
  add_dependencies(tasks_tests test_plugin_${plugin})
endforeach()
target_compile_definitions(tasks_tests PRIVATE EMUSIM_TEST_PLUGIN_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plugins")

# Tasks end at rest: one more second of settling changes no joint's work by more than 1 % (+ 0.1
# mJ), per shipped task and condition; the Spartan task's stated exception (issue 18).
add_test(NAME tasks.settle_rule_of_the_shipped_tasks
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/settle_rule_test.sh $<TARGET_FILE:emusim_task> ${PROJECT_SOURCE_DIR}/models
          ${CMAKE_CURRENT_BINARY_DIR}/settle_rule)
set_tests_properties(tasks.settle_rule_of_the_shipped_tasks PROPERTIES LABELS long)

# Astronauts as inputs: the Spartan task on the shipped astronaut folders via the task file's
# `astronaut` row (issue 21).
add_test(NAME tasks.spartan_task_on_the_shipped_astronauts
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scaled_astronauts_test.sh $<TARGET_FILE:emusim_task> ${PROJECT_SOURCE_DIR}/models
          ${CMAKE_CURRENT_BINARY_DIR}/scaled_astronauts $<TARGET_FILE:emusim_sweep>)

emusim_time_limits_here()
