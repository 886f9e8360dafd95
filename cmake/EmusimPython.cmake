# The one Python of emusim: found once, at configure time, and used by every script and figure
# step (the programs start it by its absolute path; the scripts copied into bin/ carry it in
# their first line). It must import matplotlib, which Debian installs for /usr/bin/python3
# (python3-matplotlib): another python3 earlier on the PATH (a pyenv or conda one, say) often
# lacks it, so /usr/bin/python3 is tried before the PATH's. EMUSIM_PYTHON on the cmake command
# line chooses another interpreter; it is checked the same way.
function(emusim_python_has_matplotlib python result)
  execute_process(COMMAND ${python} -c "import matplotlib, numpy"
    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    set(${result} TRUE PARENT_SCOPE)
  else()
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()

if(EMUSIM_PYTHON)
  emusim_python_has_matplotlib(${EMUSIM_PYTHON} ok)
  if(NOT ok)
    message(FATAL_ERROR "EMUSIM_PYTHON=${EMUSIM_PYTHON} cannot import matplotlib and numpy "
      "(Debian: apt-get install python3-matplotlib, then use /usr/bin/python3)")
  endif()
else()
  set(candidates /usr/bin/python3)
  find_program(EMUSIM_PATH_PYTHON3 NAMES python3 NO_CACHE)
  if(EMUSIM_PATH_PYTHON3)
    list(APPEND candidates ${EMUSIM_PATH_PYTHON3})
  endif()
  set(found "")
  foreach(candidate ${candidates})
    if(NOT found AND EXISTS ${candidate})
      emusim_python_has_matplotlib(${candidate} ok)
      if(ok)
        set(found ${candidate})
      endif()
    endif()
  endforeach()
  if(NOT found)
    # The libraries and programs build without it; the figure steps then fail with a clear error
    # naming this interpreter (every program has --no-figures).
    set(found /usr/bin/python3)
    message(WARNING "no Python with matplotlib found (tried: ${candidates}); figures will fail until "
      "python3-matplotlib is installed (apt-get install python3-matplotlib) and cmake is run again")
  endif()
  set(EMUSIM_PYTHON ${found} CACHE FILEPATH "The Python interpreter (with matplotlib) of every emusim script" FORCE)
endif()
message(STATUS "emusim scripts run with ${EMUSIM_PYTHON}")

# Every script a user runs, copied into bin/ beside the programs with EMUSIM_PYTHON as its first
# line (rebuilt when the source changes), and installed there. The programs find their figure
# scripts beside themselves (foundation/PythonScripts.h), in the build tree and installed alike.
set(EMUSIM_SCRIPTS "" CACHE INTERNAL "scripts copied into bin/")
function(emusim_add_script source)
  get_filename_component(name ${source} NAME)
  get_filename_component(absolute ${source} ABSOLUTE)
  set(output ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${name})
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${absolute} -DOUTPUT=${output} -DPYTHON=${EMUSIM_PYTHON}
            -P ${PROJECT_SOURCE_DIR}/cmake/copy_script.cmake
    DEPENDS ${absolute} ${PROJECT_SOURCE_DIR}/cmake/copy_script.cmake
    COMMENT "script bin/${name}")
  set(EMUSIM_SCRIPTS ${EMUSIM_SCRIPTS} ${output} CACHE INTERNAL "")
  install(PROGRAMS ${output} DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
