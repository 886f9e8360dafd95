# Every program's command line (foundation CommandLine.h, CLI11): --help, --version and the
# number rules per program; the shipped-name lookup; the program target emusim_sweep.
set(EMUSIM_PROGRAMS emusim_task inverse_dynamics emusim_sweep identify_suit_joint hysteresis_trace
                    spartan_payload elbow_hysteresis_test)
# Numeric options a program parses itself (a list, a range): the number rules are checked on them too.
set(EMUSIM_EXTRA_NUMERIC_inverse_dynamics --gravity)
set(EMUSIM_EXTRA_NUMERIC_emusim_sweep --runs)
foreach(program ${EMUSIM_PROGRAMS})
  if(NOT TARGET ${program})
    continue()  # e.g. EMUSIM_BUILD_EXAMPLES=OFF
  endif()
  get_target_property(dir ${program} SOURCE_DIR)
  get_target_property(sources ${program} SOURCES)
  list(GET sources 0 source)
  add_test(NAME tools.${program}_command_line
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:${program}> ${dir}/${source} ${PROJECT_VERSION}
            ${CMAKE_CURRENT_BINARY_DIR}/${program} ${EMUSIM_EXTRA_NUMERIC_${program}})
endforeach()

if(TARGET emusim_task AND TARGET emusim_sweep)
  add_test(NAME tools.mistyped_shipped_name_lists_the_shipped_names
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shipped_names_test.sh $<TARGET_FILE:emusim_task> $<TARGET_FILE:emusim_sweep>
            ${PROJECT_SOURCE_DIR}/models ${CMAKE_CURRENT_BINARY_DIR}/shipped_names)
  add_test(NAME tools.emusim_sweep_target_is_the_program
    COMMAND ${CMAKE_COMMAND} -DTYPE=$<TARGET_PROPERTY:emusim_sweep,TYPE> -DFILE=$<TARGET_FILE:emusim_sweep>
            -DLIBRARY_FILE=$<TARGET_FILE:emusim_sweep_lib> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_program_target.cmake)
endif()

# The number rules themselves (CommandLine.h): each rule's edges.
emusim_add_test(command_line_tests SOURCES command_line_tests.cpp DEPENDS emusim::foundation)

emusim_time_limits_here()
