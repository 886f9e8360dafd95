# Helper functions shared by every folder of emusim.

set(EMUSIM_LIBRARY_TARGETS "" CACHE INTERNAL "emusim library targets")

# Warnings on everywhere; -Werror when EMUSIM_WERROR is set (CI).
function(emusim_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    $<$<BOOL:${EMUSIM_WERROR}>:-Werror>)
endfunction()

# Debian's libsimbody 3.7 was built without NDEBUG and SimTK::StateImpl has
# members that exist only #ifndef NDEBUG, so code compiled with -DNDEBUG sees a
# different State layout and segfaults (notes/simbody-3.7.md section 0).
# PUBLIC so that every consumer of a Simbody-based emusim target inherits it.
function(emusim_use_simbody target)
  target_link_libraries(${target} PUBLIC ${Simbody_LIBRARIES})
  target_compile_options(${target} PUBLIC -UNDEBUG)
endfunction()

# emusim_add_library(<name> SOURCES ... [DEPENDS ...] [SIMBODY])
# Creates emusim_<name>, alias emusim::<name>, with headers in <folder>/include.
function(emusim_add_library name)
  cmake_parse_arguments(ARG "SIMBODY" "" "SOURCES;DEPENDS" ${ARGN})
  set(target emusim_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(emusim::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME emusim_${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_compile_definitions(${target} PRIVATE
    EMUSIM_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    EMUSIM_INSTALL_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/emusim/models")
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
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set(EMUSIM_LIBRARY_TARGETS ${EMUSIM_LIBRARY_TARGETS} ${target} CACHE INTERNAL "")
endfunction()

# emusim_add_tool(<name> SOURCES ... DEPENDS ...): a command-line program in build/bin, installed.
function(emusim_add_tool name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  emusim_set_warnings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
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
