# cmake -DSOURCE=script.py -DOUTPUT=bin/script.py -DPYTHON=/usr/bin/python3 -P copy_script.cmake
# Copies a Python script with its first line (#!...) replaced by #!PYTHON, executable.
file(READ ${SOURCE} text)
string(REGEX REPLACE "^#![^\n]*\n" "" body "${text}")
get_filename_component(dir ${OUTPUT} DIRECTORY)
get_filename_component(name ${OUTPUT} NAME)
set(staging ${dir}/.scripts-staging)
file(WRITE ${staging}/${name} "#!${PYTHON}\n${body}")
file(COPY ${staging}/${name} DESTINATION ${dir}
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
file(REMOVE ${staging}/${name})
