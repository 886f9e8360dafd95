# Helper functions shared by every folder of emusim.

set(EMUSIM_LIBRARY_TARGETS "" CACHE INTERNAL "emusim library targets")
set(EMUSIM_TOOL_TARGETS "" CACHE INTERNAL "emusim program targets")

# Relocatable install: nothing installed holds an absolute path. The installed programs find
# libemusim_foundation.so through an RPATH relative to themselves, and the library finds the
# models folder relative to itself (foundation/src/ModelFiles.cpp), so a prefix that is moved
# after `cmake --install` still works. Both relative paths are computed here from the
# GNUInstallDirs variables (they may be changed on the command line).
file(RELATIVE_PATH EMUSIM_BINDIR_TO_LIBDIR
  ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
file(RELATIVE_PATH EMUSIM_LIBDIR_TO_MODELS
  ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/emusim/models)
set(CMAKE_INSTALL_RPATH "$ORIGIN/${EMUSIM_BINDIR_TO_LIBDIR}")

# Warnings on everywhere; -Werror when EMUSIM_WERROR is set (CI).
function(emusim_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    $<$<BOOL:${EMUSIM_WERROR}>:-Werror>)
endfunction()

# Debian's libsimbody 3.7 was built without NDEBUG and SimTK::StateImpl has
# members that exist only #ifndef NDEBUG, so code compiled with -DNDEBUG sees a
# different State layout and segfaults (models/SOURCES.md [B1]).
# PUBLIC so that every consumer of a Simbody-based emusim target inherits it.
function(emusim_use_simbody target)
  target_link_libraries(${target} PUBLIC ${Simbody_LIBRARIES})
  target_compile_options(${target} PUBLIC -UNDEBUG)
endfunction()

# emusim_add_library(<name> SOURCES ... [DEPENDS ...] [SIMBODY] [TARGET <target>])
# Creates the shared library libemusim_<name>.so, alias emusim::<name> (installed as that too),
# with headers in <folder>/include. Its CMake target is emusim_<name>, or <target> where a
# program carries that name (a program's target is named as the program, so that
# `cmake --build build --target emusim_sweep` builds the program emusim_sweep: the sweep
# library's target is emusim_sweep_lib). Shared, every one: a plugin (TaskPluginLoader.h) must register its task types
# in the one registry the program uses, which a static copy inside the plugin would not be; and
# foundation locates the installed models folder relative to its own file.
function(emusim_add_library name)
  cmake_parse_arguments(ARG "SIMBODY;SHARED" "TARGET" "SOURCES;DEPENDS" ${ARGN})
  set(target emusim_${name})
  if(ARG_TARGET)
    set(target ${ARG_TARGET})
  endif()
  add_library(${target} SHARED ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  add_library(emusim::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME emusim_${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  if(ARG_DEPENDS)
    target_link_libraries(${target} PUBLIC ${ARG_DEPENDS})
  endif()
  if(ARG_SIMBODY)
    emusim_use_simbody(${target})
  endif()
  emusim_set_warnings(${target})
  install(TARGETS ${target} EXPORT emusimTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "*.in" EXCLUDE)
  set(EMUSIM_LIBRARY_TARGETS ${EMUSIM_LIBRARY_TARGETS} ${target} CACHE INTERNAL "")
endfunction()

# emusim_add_tool(<name> SOURCES ... DEPENDS ...): the command-line program <name> in build/bin,
# installed; its target is <name> too.
function(emusim_add_tool name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  emusim_set_warnings(${name})
  # Its figure script (if any) lies beside it in bin/ (cmake/EmusimPython.cmake).
  add_dependencies(${name} emusim_scripts)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set(EMUSIM_TOOL_TARGETS ${EMUSIM_TOOL_TARGETS} ${name} CACHE INTERNAL "")
endfunction()

# An install copies only what is built. The Quick start builds one program, so a plain
# `cmake --install` after it would stop at the first missing file with the prefix half filled.
# The first install rule (emusim_install_guard, called before any folder adds its rules) checks
# that every file to install is built and stops before anything is copied; the target
# emusim_install_set (emusim_install_set_target, called last) builds exactly those files.
function(emusim_install_guard)
  install(CODE "include(\"${PROJECT_BINARY_DIR}/emusim_install_guard.cmake\")")
endfunction()

function(emusim_install_set_target)
  add_custom_target(emusim_install_set DEPENDS ${EMUSIM_LIBRARY_TARGETS} ${EMUSIM_TOOL_TARGETS} emusim_scripts
                    ${EMUSIM_PYTHON_TARGETS})
  set(files "")
  set(targets ${EMUSIM_LIBRARY_TARGETS} ${EMUSIM_TOOL_TARGETS})
  if(EMUSIM_PYTHON_MODULE)
    list(APPEND targets emusim_python)
  endif()
  foreach(target ${targets})
    string(APPEND files "  \"$<TARGET_FILE:${target}>\"\n")
  endforeach()
  foreach(script ${EMUSIM_SCRIPTS} ${EMUSIM_PYTHON_FILES})
    string(APPEND files "  \"${script}\"\n")
  endforeach()
  file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/emusim_install_guard.cmake CONTENT
"# Generated by emusim_install_set_target (cmake/EmusimTargets.cmake).
set(emusim_installed_files
${files})
set(missing \"\")
foreach(f \${emusim_installed_files})
  if(NOT EXISTS \"\${f}\")
    string(APPEND missing \"\\n  \${f}\")
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR \"emusim: not installing, nothing was copied: these files are not built yet:\${missing}\\n\"
    \"Build them first (cmake --build ${PROJECT_BINARY_DIR} --target emusim_install_set), \"
    \"or use: bash cmake/quickstart.sh install PREFIX\")
endif()
")
endfunction()

# Installable CMake package: find_package(emusim) gives emusim::<lib> and emusim::emusim.
function(emusim_install_package)
  include(CMakePackageConfigHelpers)
  set(cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/emusim)
  install(EXPORT emusimTargets NAMESPACE emusim:: DESTINATION ${cmake_dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/emusimConfig.cmake.in
    ${PROJECT_BINARY_DIR}/emusimConfig.cmake INSTALL_DESTINATION ${cmake_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/emusimConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/emusimConfig.cmake
    ${PROJECT_BINARY_DIR}/emusimConfigVersion.cmake DESTINATION ${cmake_dir})
endfunction()
