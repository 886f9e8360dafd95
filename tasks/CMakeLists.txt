# emusim::tasks: task drivers on the astronaut (suited or unsuited).
emusim_add_library(tasks
  SOURCES src/Astronaut.cpp
  DEPENDS emusim::humanmodel emusim::suitjoint
  SIMBODY)
