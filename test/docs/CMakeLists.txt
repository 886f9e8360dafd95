# The documentation is checked like code: README.md and docs/**/*.md.
# - docs.links_hold: every relative link and #anchor resolves, every page is reachable;
# - docs.link_checker_fails_on_a_broken_link: the same checker on a fixture with faults;
# - docs.command_checks_fail_on_the_fixture: the command checker and the runner on a fixture with
#   an unmarked block, a block without a language, a marker naming no test and a failing command;
# - docs.readme_at_most_250_lines: the README stays one screen;
# - docs.commands_run_by_tests: every ```sh and ```python block is marked, and each marked block is
#   run by the docs.run.* test it names (below), which extracts it from the page and runs it as
#   written (a python block as one script, with EMUSIM_PYTHON and the build tree's package).
# (The ```cpp blocks: foundation.readme_snippets_match_their_files.)
set(docs_checker ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links.py)
add_test(NAME docs.links_hold COMMAND /usr/bin/python3 ${docs_checker} ${PROJECT_SOURCE_DIR})
add_test(NAME docs.link_checker_fails_on_a_broken_link
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links_fixture_test.sh ${docs_checker}
    ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/broken_links)
add_test(NAME docs.command_checks_fail_on_the_fixture
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_commands_fixture_test.sh ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/unmarked_commands ${PROJECT_BINARY_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/fixture_fails)
add_test(NAME docs.readme_at_most_250_lines
  COMMAND /usr/bin/python3 ${docs_checker} --max-lines 250 ${PROJECT_SOURCE_DIR}/README.md)

# emusim_doc_block(NAME PAGES page... [LABELS label...] [NEEDS target...] [REUSES OTHER]): the CTest
# docs.run.NAME runs every block marked <!-- run-by-test: docs.run.NAME --> of the pages, in order,
# in one scratch folder; with REUSES, in docs.run.OTHER's folder after it (a CTest fixture), so
# a page that goes on from another's results does not redo them. Only where the programs it needs are built; else the checker is told it is not.
set(docs_not_built "")
function(emusim_doc_block name)
  cmake_parse_arguments(ARG "" "REUSES" "PAGES;LABELS;NEEDS" ${ARGN})
  foreach(target ${ARG_NEEDS})
    if(NOT TARGET ${target})
      # Only EMUSIM_BUILD_EXAMPLES=OFF leaves a program out, and only a missing pybind11 the Python
      # package (emusim_python); otherwise a missing target is a misnamed one (a renamed program
      # once left four of these tests undefined, and unnoticed).
      if(EMUSIM_BUILD_EXAMPLES AND NOT (target STREQUAL "emusim_python" AND NOT EMUSIM_PYTHON_MODULE))
        message(FATAL_ERROR "test/docs: docs.run.${name} needs the program target '${target}', which this build does not define")
      endif()
      set(docs_not_built "${docs_not_built},docs.run.${name}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  set(pages)
  foreach(page ${ARG_PAGES})
    list(APPEND pages ${PROJECT_SOURCE_DIR}/${page})
  endforeach()
  set(test docs.run.${name})
  set(work ${name})
  if(ARG_REUSES)
    set(work ${ARG_REUSES})
  endif()
  add_test(NAME ${test}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_block.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/${work} ${test} ${pages})
  # ```python blocks run with the configured Python and the build tree's package.
  set(environment "EMUSIM_PYTHON=${EMUSIM_PYTHON}")
  set_tests_properties(${test} PROPERTIES FIXTURES_SETUP docs_${name})
  if(ARG_REUSES)
    set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED docs_${ARG_REUSES})
    list(APPEND environment DOC_BLOCK_REUSE_WORK=1)
  endif()
  set_tests_properties(${test} PROPERTIES ENVIRONMENT "${environment}")
  emusim_time_limit(${test} limit)
  set_tests_properties(${test} PROPERTIES TIMEOUT ${limit})
  if(ARG_LABELS)
    set_tests_properties(${test} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()

emusim_doc_block(tool_help
  PAGES docs/tools/emusim_task.md docs/tools/inverse_dynamics.md docs/tools/emusim_sweep.md
        docs/tools/spartan_payload.md docs/tools/identify_suit_joint.md docs/tools/hysteresis_trace.md
        docs/tools/elbow_hysteresis_test.md
  NEEDS emusim_task inverse_dynamics emusim_sweep spartan_payload identify_suit_joint
        hysteresis_trace elbow_hysteresis_test)
emusim_doc_block(guide_task_types PAGES docs/guide.md NEEDS emusim_task)
emusim_doc_block(readme_task PAGES README.md docs/work-split.md NEEDS emusim_task)
emusim_doc_block(suit_cost
  PAGES docs/tools/identify_suit_joint.md docs/tools/inverse_dynamics.md README.md
  NEEDS identify_suit_joint inverse_dynamics)
# The shipped sweeps and the break-point search take minutes: label long, as their own tests.
emusim_doc_block(sweeps PAGES docs/tools/emusim_sweep.md docs/sweep-studies.md LABELS long
  NEEDS emusim_sweep)
emusim_doc_block(break_points PAGES docs/break-points.md docs/guide.md LABELS long
  NEEDS emusim_sweep spartan_payload)
emusim_doc_block(spartan_results PAGES docs/spartan-results.md LABELS long REUSES break_points
  NEEDS emusim_sweep spartan_payload)
# The README's Python calls and the Python page's examples, run with the build tree's package.
emusim_doc_block(python PAGES README.md docs/python.md NEEDS emusim_python)
add_test(NAME docs.commands_run_by_tests
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_commands.py ${PROJECT_SOURCE_DIR}
    ${PROJECT_BINARY_DIR} "${docs_not_built}")

emusim_time_limits_here()
