# emusim::tasks: task drivers on the astronaut (suited or unsuited).
emusim_add_library(tasks
  SOURCES
    src/Astronaut.cpp
    src/JointWork.cpp
    src/ModelScaling.cpp
    src/PayloadPath.cpp
    src/PayloadTaskOptions.cpp
    src/PayloadTaskRunner.cpp
    src/PayloadTranslationTask.cpp
    src/SensitivityStudy.cpp
    src/StaticEquilibrium.cpp
    src/StudyFiles.cpp
    src/StudyReport.cpp
  DEPENDS emusim::humanmodel emusim::suitjoint
  SIMBODY)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(emusim_tasks PRIVATE Eigen3::Eigen)
find_package(Threads REQUIRED)
target_link_libraries(emusim_tasks PUBLIC Threads::Threads)  # PayloadTaskRunner's thread pool
