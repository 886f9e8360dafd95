// emusim._emusim: the compiled part of the Python package emusim (python/emusim/ is the rest).
// Every call goes to the C++ libraries; nothing here computes a result of its own.
#include "Bindings.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/ModelFiles.h"
#include "emusim/foundation/UsageError.h"
#include "emusim/foundation/Version.h"

namespace py = pybind11;

PYBIND11_MODULE(_emusim, m) {
  m.doc() = "emusim's C++ libraries (use the package emusim, which wraps this module)";
  m.attr("__version__") = EMUSIM_VERSION_STRING;
  // emusim::Error and UsageError arrive as emusim.Error, with the C++ message unchanged.
  static py::exception<emusim::Error> error(m, "Error", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const emusim::Error& e) {
      error(e.what());
    } catch (const emusim::UsageError& u) {
      error(u.message.c_str());
    }
  });
  m.def("models_dir", &emusim::modelsDirectory, "The models folder in use ($EMUSIM_MODELS_DIR, the install's, or the source tree's).");
  emusim::python::bindSuitJoint(m);
  emusim::python::bindTasks(m);
  emusim::python::bindInverseDynamics(m);
  emusim::python::bindSweeps(m);
}
