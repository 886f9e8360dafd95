#pragma once
// The parts of the module emusim._emusim, one file each (module.cpp puts them together).
#include <pybind11/pybind11.h>

namespace emusim::python {

void bindSuitJoint(pybind11::module_& m);        // SuitJointBindings.cpp
void bindTasks(pybind11::module_& m);            // TaskBindings.cpp
void bindInverseDynamics(pybind11::module_& m);  // InverseDynamicsBindings.cpp
void bindSweeps(pybind11::module_& m);           // SweepBindings.cpp

}  // namespace emusim::python
