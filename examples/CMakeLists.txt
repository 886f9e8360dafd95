# One executable per task; each also runs under CTest (test/examples).
emusim_add_tool(elbow_hysteresis_test SOURCES elbow_hysteresis_test.cpp DEPENDS emusim::suitjoint)

if(TARGET emusim::spartan)
  find_package(Threads REQUIRED)
  emusim_add_tool(spartan_payload SOURCES spartan_payload.cpp DEPENDS emusim::spartan emusim::replay Threads::Threads)
endif()
