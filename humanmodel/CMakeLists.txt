# emusim::humanmodel: the astronaut built from URDF (urdfdom) as a Simbody system, passive joint
# impedance, EMU mass bodies, and inverse dynamics of recorded motions.
find_path(EMUSIM_TINYXML_INCLUDE_DIR tinyxml.h)
find_library(EMUSIM_TINYXML_LIBRARY tinyxml)
if(NOT EMUSIM_TINYXML_INCLUDE_DIR OR NOT EMUSIM_TINYXML_LIBRARY)
  message(FATAL_ERROR "humanmodel needs TinyXML (Debian: libtinyxml-dev, a dependency of liburdfdom-dev)")
endif()

emusim_add_library(humanmodel
  SOURCES
    src/EmuMassProperties.cpp
    src/HumanModel.cpp
    src/InverseDynamicsSolver.cpp
    src/JointRangeCheck.cpp
    src/KinematicsTable.cpp
    src/LoopClosure.cpp
    src/PassiveJointForce.cpp
    src/PassiveJointLaw.cpp
    src/Posture.cpp
    src/UrdfDescription.cpp
  DEPENDS emusim::foundation
  SIMBODY)
# urdfdom and TinyXML are implementation details (no public header includes them).
target_link_libraries(emusim_humanmodel PRIVATE urdfdom::urdfdom_model ${EMUSIM_TINYXML_LIBRARY})
target_include_directories(emusim_humanmodel SYSTEM PRIVATE ${EMUSIM_TINYXML_INCLUDE_DIR})

