# The CTest suite. Catch2 v2 test cases are registered one by one (catch_discover_tests).
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(emusim_catch_main STATIC catch_main.cpp)
target_link_libraries(emusim_catch_main PUBLIC Catch2::Catch2)

include(${CMAKE_CURRENT_SOURCE_DIR}/TimeLimits.cmake)

# emusim_add_test(<name> SOURCES ... DEPENDS ...): one Catch2 executable, every case a CTest,
# each with the executable's time limit from TimeLimits.cmake.
function(emusim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE emusim_catch_main ${ARG_DEPENDS})
  target_compile_definitions(${name} PRIVATE
    EMUSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data"
    EMUSIM_MODELS_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}/models")
  emusim_set_warnings(${name})
  emusim_time_limit(${name} limit)
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT ${limit})
endfunction()

add_subdirectory(foundation)
add_subdirectory(suitmodel)
add_subdirectory(suitjoint)
if(EMUSIM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/humanmodel/CMakeLists.txt)
  add_subdirectory(humanmodel)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tasks/CMakeLists.txt AND TARGET emusim::tasks)
  add_subdirectory(tasks)
endif()
# The out-of-tree plugin example (examples/plugin) built against the installed package.
if(TARGET emusim_task)
  add_subdirectory(plugin)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sweep/CMakeLists.txt AND TARGET emusim::sweep)
  add_subdirectory(sweep)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studies/spartan/CMakeLists.txt AND TARGET emusim::spartan)
  add_subdirectory(studies/spartan)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/replay/CMakeLists.txt AND TARGET emusim::replay)
  add_subdirectory(replay)
endif()
# The Slurm engine against a real single-node cluster (needs root and slurm-wlm, munge).
if(TARGET emusim_sweep)
  add_subdirectory(slurm)
endif()
# The replay page (issue 24): its writer, and the page and video in headless chromium.
if(COMMAND emusim_replay_page_sources)
  add_subdirectory(replay_page)
endif()
# Every program's command line (CommandLine.h): --help, --version, the number rules.
add_subdirectory(tools)
add_subdirectory(hardening)
add_subdirectory(docs)
# The Python module under pytest (or one skipped test without it).
add_subdirectory(python)
add_subdirectory(fuzz)
if(EMUSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
