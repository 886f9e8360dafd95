# emusim::tasks: the task framework (scene builder, task interface, generic runner, constrained
# inverse dynamics, task files, each condition's result files) and the tasks shipped with it, on
# the astronaut (suited or not). The Spartan study is emusim::spartan (studies/spartan).
emusim_add_library(tasks
  SOURCES
    src/Astronaut.cpp
    src/ConditionFiles.cpp
    src/ConstrainedInverseDynamicsSolver.cpp
    src/EnergyBalance.cpp
    src/FrameStepper.cpp
    src/HandwheelTask.cpp
    src/HandwheelTaskType.cpp
    src/JointStrength.cpp
    src/JointWork.cpp
    src/ModelScaling.cpp
    src/MotionInverseDynamics.cpp
    src/MotionSuitCost.cpp
    src/TaskJobs.cpp
    src/ModuleExtractionTask.cpp
    src/ModuleExtractionTaskType.cpp
    src/PayloadPath.cpp
    src/PayloadTaskOptions.cpp
    src/ParameterSpec.cpp
    src/PayloadTranslationTask.cpp
    src/PayloadTranslationTaskType.cpp
    src/PhysicalRange.cpp
    src/ResultValidity.cpp
    src/SceneBuilder.cpp
    src/SceneAssembly.cpp
    src/SceneFinalize.cpp
    src/ShippedTaskTypes.cpp
    src/StaticEquilibrium.cpp
    src/SuitCostSummary.cpp
    src/SuitJointAlongMotion.cpp
    src/TabulatedJointTorques.cpp
    src/TaskBatch.cpp
    src/TaskCondition.cpp
    src/TaskDefinition.cpp
    src/TaskFile.cpp
    src/TaskInverseDynamics.cpp
    src/TaskOptions.cpp
    src/TaskPluginLoader.cpp
    src/TaskRunner.cpp
    src/TaskSummary.cpp
    src/TaskTypeRegistry.cpp
    src/TaskWork.cpp
    src/UnitDirection.cpp
    src/VectorParameter.cpp
  DEPENDS emusim::humanmodel emusim::suitjoint
  SIMBODY)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(emusim_tasks PRIVATE Eigen3::Eigen)
find_package(Threads REQUIRED)
target_link_libraries(emusim_tasks PUBLIC Threads::Threads)  # TaskBatch's thread pool
target_link_libraries(emusim_tasks PRIVATE ${CMAKE_DL_LIBS})  # TaskPluginLoader

emusim_add_tool(emusim_task SOURCES tools/emusim_task.cpp DEPENDS emusim::tasks)
emusim_add_tool(inverse_dynamics SOURCES tools/inverse_dynamics.cpp DEPENDS emusim::tasks)
