emusim_add_test(tasks_tests SOURCES astronaut_test.cpp payload_task_test.cpp joint_work_test.cpp static_equilibrium_test.cpp
  study_report_test.cpp constrained_id_test.cpp task_runner_test.cpp
  motion_inverse_dynamics_test.cpp posture_validity_test.cpp DEPENDS emusim::tasks)
