# Foundation checks: a Release build that includes Simbody must not segfault, the installed
# CMake package must be usable by a consumer project (also after the prefix is moved), the
# README's C++ snippets are the files that consumer builds, and the models lookup keeps its order.

# Built in the same (Release) configuration as everything else; emusim_use_simbody adds -UNDEBUG.
add_executable(simbody_release_smoke simbody_release_smoke.cpp)
emusim_use_simbody(simbody_release_smoke)
emusim_set_warnings(simbody_release_smoke)
add_test(NAME foundation.simbody_code_built_as_${CMAKE_BUILD_TYPE}_runs COMMAND simbody_release_smoke)

# Install the build tree into a scratch prefix, move the prefix, then configure, build and run
# a tiny consumer and every README snippet against the moved prefix (run_consumer.cmake).
add_test(NAME foundation.install_tree_consumer_builds_and_runs
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-prefix
    -DDATADIR=${CMAKE_INSTALL_DATADIR}
    -DBINDIR=${CMAKE_INSTALL_BINDIR}
    -DSOURCE_MODELS=${PROJECT_SOURCE_DIR}/models
    -DCONSUMER_SOURCE=${PROJECT_SOURCE_DIR}/test/consumer
    -DCONSUMER_BINARY=${CMAKE_CURRENT_BINARY_DIR}/consumer-build
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    # The consumer is built like the suite (compiler and flags, e.g. the sanitizer lane's).
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(foundation.install_tree_consumer_builds_and_runs
  PROPERTIES RUN_SERIAL TRUE)

# The one models-folder lookup: its order in the build tree (the installed case is above).
emusim_add_test(foundation_tests SOURCES model_files_test.cpp output_folder_test.cpp text_tables_last_line_test.cpp
  console_table_test.cpp progress_test.cpp
  DEPENDS emusim::foundation emusim::suitmodel emusim::humanmodel)

# Every ```cpp block of README.md and docs/**/*.md is a snippet file of test/consumer/snippets, verbatim.
add_test(NAME foundation.readme_snippets_match_their_files
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_snippets.sh ${PROJECT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/test/consumer/snippets)

# Every test has a time limit (test/TimeLimits.cmake), Catch2 cases included, and no Catch2
# case name is split by CTest (a ';' in it).
add_test(NAME foundation.every_test_has_a_time_limit
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_time_limits.py ${CMAKE_CTEST_COMMAND} ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR}/test)

# One Python: the scripts in bin/ and the figure steps use the configured interpreter even when
# another python3 comes first on the PATH; every script answers --help and writes nothing.
add_test(NAME foundation.scripts_run_with_the_configured_python
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/one_python_test.sh ${PROJECT_BINARY_DIR}/bin ${EMUSIM_PYTHON} ${PROJECT_SOURCE_DIR})
add_test(NAME foundation.every_script_answers_help
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts_help_test.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})

# The install right after the Quick start, in a fresh copy of the source: a plain cmake --install
# refuses (nothing copied) and quickstart.sh install builds what is missing and installs.
add_test(NAME foundation.install_after_quickstart_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_after_quickstart_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(foundation.install_after_quickstart_run PROPERTIES LABELS long)

emusim_time_limits_here()
