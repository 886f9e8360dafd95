# Every example runs under CTest.
add_test(NAME examples.elbow_hysteresis_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/elbow_hysteresis_example_test.sh
          $<TARGET_FILE:elbow_hysteresis_test> $<TARGET_FILE:hysteresis_trace>
          ${PROJECT_SOURCE_DIR}/examples/plot_elbow_hysteresis.py ${CMAKE_CURRENT_BINARY_DIR}/elbow)
