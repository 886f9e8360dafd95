# The replay page (issue 24): the page writer's unit tests, and the page and its video in Debian's
# headless chromium (label "browser"; exit 77, skipped, where npm, chromium or ffmpeg is missing).
if(TARGET emusim::replay)
  set(replay_page_lib emusim::replay)
else()
  # Without the library replay/ (branch replay-glb not merged yet), the page writer is built here on its own.
  add_library(emusim_replay_page_for_tests STATIC)
  target_include_directories(emusim_replay_page_for_tests PUBLIC ${PROJECT_SOURCE_DIR}/replay/include)
  emusim_replay_page_sources(emusim_replay_page_for_tests)
  emusim_set_warnings(emusim_replay_page_for_tests)
  set(replay_page_lib emusim_replay_page_for_tests)
endif()

emusim_add_test(replay_page_tests SOURCES replay_page_tests.cpp DEPENDS ${replay_page_lib})

# A replay.html (and with --video an MP4) from a .glb and a curves CSV, through ReplayPage.
add_executable(replay_test_page write_test_page.cpp)
target_link_libraries(replay_test_page PRIVATE ${replay_page_lib})
emusim_set_warnings(replay_test_page)

set(python /usr/bin/python3)
add_test(NAME replay.page_in_headless_chromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_browser_test.sh ${EMUSIM_REPLAY_WEB_BUILD_DIR}
          $<TARGET_FILE:replay_test_page> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser ${python})
add_test(NAME replay.video_mp4
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_video_test.sh ${EMUSIM_REPLAY_WEB_BUILD_DIR}
          $<TARGET_FILE:replay_test_page> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/video ${python})
set_tests_properties(replay.page_in_headless_chromium replay.video_mp4 PROPERTIES
  LABELS browser SKIP_RETURN_CODE 77 RESOURCE_LOCK headless_chromium)
# A real run's page, where emusim_task writes the .glb (the library replay/, branch replay-glb).
if(TARGET emusim_task AND TARGET emusim::replay)
  add_test(NAME replay.real_task_page_in_headless_chromium
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_real_page_test.sh $<TARGET_FILE:emusim_task> ${PROJECT_SOURCE_DIR}/models
            ${EMUSIM_REPLAY_WEB_BUILD_DIR} $<TARGET_FILE:replay_test_page> ${CMAKE_CURRENT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/real_task)
  set_tests_properties(replay.real_task_page_in_headless_chromium PROPERTIES
    LABELS browser SKIP_RETURN_CODE 77 RESOURCE_LOCK headless_chromium)
endif()
emusim_time_limits_here()
