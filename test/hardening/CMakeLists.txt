# Hardening regressions (issue 10): crashes, hangs and silent wrong answers on hostile input.
# The hang tests show the operation completes (a 4 MB line parses, huge times are fitted); the
# TIMEOUT is their guard, no wall time is asserted.
emusim_add_test(hardening_tests
  SOURCES hardening_suitmodel_test.cpp hardening_humanmodel_test.cpp
  DEPENDS emusim::humanmodel emusim::suitmodel
  TIMEOUT 120)
