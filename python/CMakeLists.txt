# The Python package emusim (docs/python.md): the compiled module emusim._emusim (pybind11, on the
# C++ libraries: no second implementation) and the pure-Python files beside it. In the build tree
# the package is build/python/emusim (PYTHONPATH=build/python); installed, it is
# PREFIX/${EMUSIM_PYTHON_INSTALL_DIR}/emusim. Only built when pybind11 is found (top CMakeLists).
pybind11_add_module(emusim_python MODULE NO_EXTRAS
  src/module.cpp
  src/Arrays.cpp
  src/SuitJointBindings.cpp
  src/TaskBindings.cpp
  src/InverseDynamicsBindings.cpp
  src/SweepBindings.cpp)
set(package_dir ${PROJECT_BINARY_DIR}/python/emusim)
set_target_properties(emusim_python PROPERTIES OUTPUT_NAME _emusim LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(emusim_python PRIVATE emusim::tasks emusim::sweep emusim::spartan)
emusim_set_warnings(emusim_python)

# The pure-Python files, copied beside the module (again whenever one changes).
set(python_files __init__.py results.py runs.py sweeps.py)
set(copied "")
foreach(f ${python_files})
  add_custom_command(OUTPUT ${package_dir}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/emusim/${f} ${package_dir}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/emusim/${f})
  list(APPEND copied ${package_dir}/${f})
endforeach()
add_custom_target(emusim_python_files ALL DEPENDS ${copied})
add_dependencies(emusim_python emusim_python_files)

# Installed: the module finds the libraries relative to itself, as the programs do ($ORIGIN).
file(RELATIVE_PATH python_to_libdir ${CMAKE_INSTALL_PREFIX}/${EMUSIM_PYTHON_INSTALL_DIR}/emusim ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(emusim_python PROPERTIES INSTALL_RPATH "$ORIGIN/${python_to_libdir}")
install(TARGETS emusim_python LIBRARY DESTINATION ${EMUSIM_PYTHON_INSTALL_DIR}/emusim)
foreach(f ${python_files})
  install(FILES emusim/${f} DESTINATION ${EMUSIM_PYTHON_INSTALL_DIR}/emusim)
endforeach()
set(EMUSIM_PYTHON_TARGETS emusim_python emusim_python_files CACHE INTERNAL "the Python package's targets (install set)")
set(EMUSIM_PYTHON_FILES ${copied} CACHE INTERNAL "the Python package's copied files (install guard)")
