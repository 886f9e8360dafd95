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
option(EMUSIM_BUILD_PYTHON "Build the Python package emusim when pybind11 is found (docs/python.md)" ON)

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
# The 3D replay of a result (issue 24): glTF export.
if(EXISTS ${PROJECT_SOURCE_DIR}/replay/CMakeLists.txt)
  add_subdirectory(replay)
endif()

# Umbrella target: emusim::emusim links every library of the suite.
add_library(emusim INTERFACE)
add_library(emusim::emusim ALIAS emusim)
target_link_libraries(emusim INTERFACE ${EMUSIM_LIBRARY_TARGETS})
install(TARGETS emusim EXPORT emusimTargets)

if(EMUSIM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# The Python package (python/, docs/python.md), for EMUSIM_PYTHON, when Debian's pybind11-dev (and
# python3-dev) are installed; without them everything else builds and the Python tests are skipped.
set(EMUSIM_PYTHON_MODULE OFF CACHE INTERNAL "whether the Python package is built")
set(EMUSIM_PYTHON_TARGETS "" CACHE INTERNAL "the Python package's targets (install set)")
set(EMUSIM_PYTHON_FILES "" CACHE INTERNAL "the Python package's copied files (install guard)")
if(EMUSIM_BUILD_PYTHON AND NOT EMUSIM_FUZZ)
  set(PYBIND11_FINDPYTHON ON)
  set(Python_EXECUTABLE ${EMUSIM_PYTHON})
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    execute_process(COMMAND ${EMUSIM_PYTHON} -c "import sys; print('python%d.%d' % sys.version_info[:2])"
      OUTPUT_VARIABLE python_version OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(EMUSIM_PYTHON_INSTALL_DIR lib/${python_version}/site-packages CACHE STRING
      "Where the Python package goes under the install prefix")
    add_subdirectory(python)
    set(EMUSIM_PYTHON_MODULE ON CACHE INTERNAL "whether the Python package is built")
    message(STATUS "emusim Python package: built for ${EMUSIM_PYTHON} (pybind11 ${pybind11_VERSION})")
  else()
    message(STATUS "emusim Python package: not built (pybind11 not found: apt-get install pybind11-dev python3-dev)")
  endif()
endif()

# The replay page (issue 24): replay/web builds the three.js bundle when npm is found, and the page
# writer (replay/src/ReplayPage.cpp) is compiled into the replay library, made above.
if(EXISTS ${PROJECT_SOURCE_DIR}/replay/web/CMakeLists.txt)
  add_subdirectory(replay/web)
  if(TARGET emusim_replay)
    emusim_replay_page_sources(emusim_replay)
  endif()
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
