# cmake -P script: install emusim into PREFIX, build test/consumer against it and run it.
file(REMOVE_RECURSE ${PREFIX} ${CONSUMER_BINARY})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
# The consumer gets the suite's compiler and flags (the sanitizer lane's -fsanitize=... must
# reach its compile and link, or the link against the instrumented libraries fails).
set(toolchain)
if(CXX_COMPILER)
  list(APPEND toolchain -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${CONSUMER_BINARY}
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${PREFIX} ${toolchain}
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXE_LINKER_FLAGS}")
run(${CMAKE_COMMAND} --build ${CONSUMER_BINARY})
run(${CONSUMER_BINARY}/emusim_consumer ${PREFIX}/share/emusim/models/emu/elbow.csv)
