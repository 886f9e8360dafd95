# The Python module (python/, issue 23) under pytest: one CTest per test file so they run in
# parallel, each against the build's tools on the same inputs (test/python/test_*.py say what).
# Without the module (EMUSIM_PYTHON_MODULE off: pybind11-dev not found) one test says so and is
# reported as skipped, not passed.
if(NOT EMUSIM_PYTHON_MODULE)
  add_test(NAME python.skipped
    COMMAND sh -c "echo 'skipped: the Python module is not built (pybind11-dev not found)'; exit 77")
  set_tests_properties(python.skipped PROPERTIES SKIP_RETURN_CODE 77)
  emusim_time_limits_here()
  return()
endif()

set(python_env
  PYTHONPATH=${PROJECT_BINARY_DIR}/python
  EMUSIM_PYTHON=${EMUSIM_PYTHON}
  EMUSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  EMUSIM_BIN_DIR=${PROJECT_BINARY_DIR}/bin
  # No bytecode or pytest cache in the source tree.
  PYTHONDONTWRITEBYTECODE=1
  # The tests import only what they name (no user site, no plugins from the environment).
  PYTHONNOUSERSITE=1
  PYTEST_DISABLE_PLUGIN_AUTOLOAD=1)

# emusim_python_test(<name> <file>): python.<name> runs pytest on test/python/<file>.
function(emusim_python_test name file)
  set(test python.${name})
  add_test(NAME ${test}
    COMMAND ${EMUSIM_PYTHON} -m pytest -q -p no:cacheprovider
      --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp-${name} ${CMAKE_CURRENT_SOURCE_DIR}/${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${test} PROPERTIES ENVIRONMENT "${python_env}")
endfunction()

emusim_python_test(suit_joint test_suit_joint.py)
emusim_python_test(tasks test_tasks.py)
emusim_python_test(inverse_dynamics test_inverse_dynamics.py)
emusim_python_test(sweeps test_sweeps.py)
emusim_python_test(errors test_errors.py)
emusim_python_test(interrupts test_interrupts.py)

# The notebook docs/python-tour.ipynb, executed by EMUSIM_PYTHON's own kernel: the kernelspec is
# written here and JUPYTER_PATH points at it (the first python3 on PATH may lack numpy).
set(kernel_dir ${CMAKE_CURRENT_BINARY_DIR}/jupyter/kernels/emusim-python)
file(MAKE_DIRECTORY ${kernel_dir})
file(WRITE ${kernel_dir}/kernel.json
  "{\n  \"argv\": [\"${EMUSIM_PYTHON}\", \"-m\", \"ipykernel_launcher\", \"-f\", \"{connection_file}\"],\n"
  "  \"display_name\": \"emusim (${EMUSIM_PYTHON})\",\n  \"language\": \"python\"\n}\n")
add_test(NAME python.notebook
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.sh ${EMUSIM_PYTHON}
    ${PROJECT_SOURCE_DIR}/docs/python-tour.ipynb ${CMAKE_CURRENT_BINARY_DIR}/notebook
    ${CMAKE_CURRENT_SOURCE_DIR}/check_notebook.py
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.notebook PROPERTIES ENVIRONMENT
  "${python_env};JUPYTER_PATH=${CMAKE_CURRENT_BINARY_DIR}/jupyter")

emusim_time_limits_here()
