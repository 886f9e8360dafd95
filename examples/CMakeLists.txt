# One executable per task; each also runs under CTest (test/examples).
emusim_add_tool(elbow_hysteresis_test SOURCES elbow_hysteresis_test.cpp DEPENDS emusim::suitjoint)
install(PROGRAMS plot_elbow_hysteresis.py DESTINATION ${CMAKE_INSTALL_DATADIR}/emusim/scripts)
