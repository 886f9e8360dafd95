# Foundation checks: a Release build that includes Simbody must not segfault, and the
# installed CMake package must be usable by a consumer project.

# Built in the same (Release) configuration as everything else; emusim_use_simbody adds -UNDEBUG.
add_executable(simbody_release_smoke simbody_release_smoke.cpp)
emusim_use_simbody(simbody_release_smoke)
emusim_set_warnings(simbody_release_smoke)
add_test(NAME foundation.simbody_code_built_as_${CMAKE_BUILD_TYPE}_runs COMMAND simbody_release_smoke)

# Install the build tree into a scratch prefix, then configure, build and run a tiny consumer.
add_test(NAME foundation.install_tree_consumer_builds_and_runs
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-prefix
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
