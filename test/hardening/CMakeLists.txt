# Hardening regressions (issue 10): crashes, hangs and silent wrong answers on hostile input.
# The hang tests show the operation completes (a 4 MB line parses, huge times are fitted); the
# time limit (TimeLimits.cmake) is their guard, no wall time is asserted.
emusim_add_test(hardening_tests
  SOURCES hardening_suitmodel_test.cpp hardening_humanmodel_test.cpp
  DEPENDS emusim::humanmodel emusim::suitmodel)

# Issue 19: each bad input gets one error naming its file, row, parameter or value.
if(TARGET emusim::tasks)
  emusim_add_test(input_messages_tests
    SOURCES input_messages_test.cpp
    DEPENDS emusim::tasks emusim::humanmodel emusim::suitmodel)
endif()

emusim_time_limits_here()
