# emusim: EMU space-suit joint torques on a Simbody astronaut model.
cmake_minimum_required(VERSION 3.16)
project(emusim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EMUSIM_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(EMUSIM_BUILD_TESTS "Build the CTest suite" ON)
option(EMUSIM_BUILD_EXAMPLES "Build the example executables" ON)
option(EMUSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(EMUSIM_FUZZ "Build the libFuzzer targets of test/fuzz (clang; cmake/sanitize.sh sets it)" OFF)

# Every executable of the build tree lands in build/bin (the tools are documented there).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

include(GNUInstallDirs)
include(cmake/EmusimTargets.cmake)
include(cmake/EmusimPython.cmake)

# Simbody and urdfdom are needed by the suitjoint, humanmodel (and later) libraries only;
# the Preisach core in suitmodel does not include Simbody.
find_package(Simbody 3.7 REQUIRED)
find_package(urdfdom REQUIRED)

emusim_install_guard()  # the first install rule: nothing is copied unless everything is built
add_subdirectory(foundation)
add_subdirectory(suitmodel)
add_subdirectory(suitjoint)
if(EXISTS ${PROJECT_SOURCE_DIR}/humanmodel/CMakeLists.txt)
  add_subdirectory(humanmodel)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/tasks/CMakeLists.txt)
  add_subdirectory(tasks)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/sweep/CMakeLists.txt)
  add_subdirectory(sweep)
endif()
# Studies: each a library on top of the suite (the Spartan payload study of the thesis).
if(EXISTS ${PROJECT_SOURCE_DIR}/studies/spartan/CMakeLists.txt)
  add_subdirectory(studies/spartan)
endif()

# Umbrella target: emusim::emusim links every library of the suite.
add_library(emusim INTERFACE)
add_library(emusim::emusim ALIAS emusim)
target_link_libraries(emusim INTERFACE ${EMUSIM_LIBRARY_TARGETS})
install(TARGETS emusim EXPORT emusimTargets)

if(EMUSIM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# The figure scripts, in bin/ beside the programs (cmake/EmusimPython.cmake); every program
# depends on them, so the Quick start's one target brings its figure script along. (The two model
# generators, models/astronaut/generate_astronaut.py and models/samples/make_reach_motion.py, use
# only Python's standard library and write beside themselves: they stay in models/.)
foreach(script
    tasks/tools/plot_task.py
    suitmodel/tools/plot_identification.py
    sweep/tools/plot_sweep.py
    sweep/tools/plot_breakpoints.py
    examples/plot_elbow_hysteresis.py
    examples/plot_spartan_payload.py)
  emusim_add_script(${script})
endforeach()
add_custom_target(emusim_scripts ALL DEPENDS ${EMUSIM_SCRIPTS})
emusim_install_set_target()
if(EMUSIM_FUZZ)
  add_subdirectory(test/fuzz)
elseif(EMUSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

# Data files (major loops, URDF, task definitions) are installed beside the libraries.
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/emusim/models)
emusim_install_package()
