# emusim::replay: the 3D replay of a result (issue 24) as a glTF 2.0 binary (.glb), written by
# our own writer (no glTF library): the astronaut's segments from the URDF posed at every
# recorded frame, the EMU on suited conditions, the task's bodies and the foot restraint.
emusim_add_library(replay
  SOURCES
    src/AstronautNodes.cpp
    src/GlbContainer.cpp
    src/GltfDocument.cpp
    src/JointNodes.cpp
    src/JsonText.cpp
    src/MeshShapes.cpp
    src/MotionReplay.cpp
    src/ReplayCurvesOf.cpp
    src/ReplayGlb.cpp
    src/ReplayScene.cpp
    src/SegmentShape.cpp
    src/TaskBodyNodes.cpp
    src/TaskReplay.cpp
    src/TriangleMesh.cpp
    src/WriteReplay.cpp
  DEPENDS emusim::tasks emusim::humanmodel
  SIMBODY)

# emusim_task and inverse_dynamics (tasks/tools) write the replay with --replay-page: they link
# this library, which is made after tasks/ (it depends on it), so the links are declared here.
if(TARGET emusim_task)
  target_link_libraries(emusim_task PRIVATE emusim::replay)
endif()
if(TARGET inverse_dynamics)
  target_link_libraries(inverse_dynamics PRIVATE emusim::replay)
endif()
