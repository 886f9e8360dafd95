# emusim::replay (issue 24): unit tests of the glTF writer and the scene, and real runs of the
# tools with --replay-page checked by numbers and by the Khronos glTF-Validator (npm; the runs'
# tests exit 77, skipped, without npm, after their numeric checks).
emusim_add_test(replay_tests SOURCES replay_tests.cpp DEPENDS emusim::replay)
set(runs handwheel:emusim_task spartan_payload:emusim_task hubble_module_extraction:emusim_task
         inverse_dynamics:inverse_dynamics spartan_study:spartan_payload)
foreach(run ${runs})
  string(REPLACE ":" ";" run ${run})
  list(GET run 0 what)
  list(GET run 1 tool)
  if(NOT TARGET ${tool})
    continue()  # spartan_payload: EMUSIM_BUILD_EXAMPLES=OFF
  endif()
  add_test(NAME replay.${what}_glb_is_valid_and_where_the_run_was
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay_run_test.sh $<TARGET_FILE:${tool}> ${PROJECT_SOURCE_DIR}/models
            ${PROJECT_SOURCE_DIR}/replay/validator ${CMAKE_CURRENT_BINARY_DIR}/gltf_validator ${CMAKE_CURRENT_BINARY_DIR}/${what}
            ${what})
  set_tests_properties(replay.${what}_glb_is_valid_and_where_the_run_was PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
emusim_time_limits_here()
