# emusim::suitmodel: the EMU suit-joint Preisach model, on emusim::foundation. The core does not
# include Simbody.
emusim_add_library(suitmodel
  SOURCES
    src/BranchFit.cpp
    src/DynamometerRecording.cpp
    src/EverettSurface.cpp
    src/IdentificationOptions.cpp
    src/IdentificationReport.cpp
    src/IdentifiedSuitFile.cpp
    src/MajorLoop.cpp
    src/MajorLoopFile.cpp
    src/MonotoneCubic.cpp
    src/PreisachModel.cpp
    src/RecordingLegs.cpp
    src/RecordingReplay.cpp
    src/SuitDefinition.cpp
    src/SuitJointIdentification.cpp
    src/TransitionFamily.cpp
  DEPENDS emusim::foundation)

emusim_add_tool(hysteresis_trace SOURCES tools/hysteresis_trace.cpp DEPENDS emusim::suitmodel)

# The tool checks a recording of a named suit joint against the astronaut's range of motion
# (the URDF, read by emusim_humanmodel, defined later in the tree; resolved at generation).
emusim_add_tool(identify_suit_joint SOURCES tools/identify_suit_joint.cpp DEPENDS emusim::suitmodel emusim_humanmodel)
