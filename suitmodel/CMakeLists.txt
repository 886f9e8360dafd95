# emusim::suitmodel: the EMU suit-joint Preisach model, on emusim::foundation. The core does not
# include Simbody.
emusim_add_library(suitmodel
  SOURCES
    src/EverettSurface.cpp
    src/MajorLoop.cpp
    src/MajorLoopFile.cpp
    src/MonotoneCubic.cpp
    src/PreisachModel.cpp
    src/SuitDefinition.cpp
    src/TransitionFamily.cpp
  DEPENDS emusim::foundation)

# emusim::suitjoint: the Simbody adapter (SuitJointForce and its reversal event handler).
emusim_add_library(suitjoint
  SOURCES src/SuitJointForce.cpp
  DEPENDS emusim::suitmodel
  SIMBODY)

emusim_add_tool(hysteresis_trace SOURCES tools/hysteresis_trace.cpp DEPENDS emusim::suitmodel)
