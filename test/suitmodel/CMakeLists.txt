emusim_add_test(suitmodel_tests
  SOURCES
    csv_table_test.cpp
    major_loop_test.cpp
    monotone_cubic_test.cpp
    transition_family_test.cpp
    everett_surface_test.cpp
    preisach_model_test.cpp
    preisach_reference_test.cpp
  DEPENDS emusim::suitmodel)
