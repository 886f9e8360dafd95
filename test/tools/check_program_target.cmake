# `cmake --build build --target emusim_sweep` builds the program: the target emusim_sweep is an
# executable whose file is bin/emusim_sweep (the library's target is emusim_sweep_lib; its file
# stays libemusim_sweep.so). Arguments: -DTYPE= -DFILE= -DLIBRARY_FILE= (generator expressions).
if(NOT TYPE STREQUAL "EXECUTABLE")
  message(FATAL_ERROR "target emusim_sweep is a ${TYPE}, not the program")
endif()
get_filename_component(name ${FILE} NAME)
get_filename_component(folder ${FILE} DIRECTORY)
get_filename_component(folder ${folder} NAME)
if(NOT name STREQUAL "emusim_sweep" OR NOT folder STREQUAL "bin" OR NOT EXISTS ${FILE})
  message(FATAL_ERROR "target emusim_sweep's file is ${FILE}, expected an existing bin/emusim_sweep")
endif()
get_filename_component(lib ${LIBRARY_FILE} NAME)
if(NOT lib MATCHES "^libemusim_sweep\\.so")
  message(FATAL_ERROR "the sweep library's file is ${lib}, expected libemusim_sweep.so")
endif()
message(STATUS "emusim_sweep: ${TYPE} ${FILE}; library ${lib}")
