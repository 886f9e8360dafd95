# The replay page's web part (issue 24): three.js and the page's code (src/replay.js) bundled by esbuild
# into one file, build/replay/replay.bundle.js, which emusim::replay::ReplayPage inlines into each
# replay.html with the result's .glb and curves. npm installs the pinned packages of package-lock.json
# (three, esbuild, and playwright-core, which drives Debian's chromium for the video and the browser
# test) into build/replay/node_modules at build time; viewing a page needs no network.
#
# Added by the top CMakeLists after the library replay/ (emusim_replay), into which it then compiles the
# page writer with emusim_replay_page_sources(emusim_replay); test/replay_page builds the writer on its
# own where that library is not there.
option(EMUSIM_BUILD_REPLAY_PAGE "Build the replay page (replay.html) and the --video renderer when npm is found" ON)

set(EMUSIM_REPLAY_WEB_BUILD_DIR ${PROJECT_BINARY_DIR}/replay CACHE INTERNAL "where the page's files are built")
file(RELATIVE_PATH libdir_to_replay_web ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/emusim/replay)
set(EMUSIM_LIBDIR_TO_REPLAY_WEB ${libdir_to_replay_web} CACHE INTERNAL "the installed page's files, from the libdir")
set(EMUSIM_REPLAY_PAGE_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/../src/ReplayPage.cpp CACHE INTERNAL "the page writer")
set(EMUSIM_REPLAY_PAGE OFF CACHE INTERNAL "whether the replay page's bundle is built (npm found)")

# Compiles the page writer into `target` (a shared library of the suite; it needs emusim::foundation).
function(emusim_replay_page_sources target)
  target_sources(${target} PRIVATE ${EMUSIM_REPLAY_PAGE_SOURCE})
  target_compile_definitions(${target} PRIVATE
    EMUSIM_REPLAY_WEB_BUILD_DIR="${EMUSIM_REPLAY_WEB_BUILD_DIR}"
    EMUSIM_LIBDIR_TO_REPLAY_WEB="${EMUSIM_LIBDIR_TO_REPLAY_WEB}")
  target_link_libraries(${target} PUBLIC emusim::foundation)
  if(TARGET emusim_replay_bundle)
    add_dependencies(${target} emusim_replay_bundle)
  endif()
endfunction()

find_program(EMUSIM_NPM npm)
find_program(EMUSIM_NODE node)
if(NOT EMUSIM_BUILD_REPLAY_PAGE)
  message(STATUS "emusim replay page: off (EMUSIM_BUILD_REPLAY_PAGE=OFF)")
  return()
endif()
if(NOT EMUSIM_NPM OR NOT EMUSIM_NODE)
  message(STATUS "emusim replay page: not built (npm or node not found: apt-get install nodejs npm); "
                 "the tools then write no replay.html and the browser tests are skipped")
  return()
endif()
set(EMUSIM_REPLAY_PAGE ON CACHE INTERNAL "whether the replay page's bundle is built (npm found)")
message(STATUS "emusim replay page: built with ${EMUSIM_NPM} into ${EMUSIM_REPLAY_WEB_BUILD_DIR}")

set(out ${EMUSIM_REPLAY_WEB_BUILD_DIR})
# The files used as they are: copied at configure time (and again when they change).
foreach(file replay.html.in chromium.mjs render_video.mjs package.json package-lock.json)
  configure_file(${file} ${out}/${file} COPYONLY)
endforeach()
# npm writes node_modules/.package-lock.json on every install: the stamp of `npm ci`.
add_custom_command(OUTPUT ${out}/node_modules/.package-lock.json
  COMMAND ${EMUSIM_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${out}
  DEPENDS ${out}/package.json ${out}/package-lock.json
  COMMENT "replay page: npm ci (three, esbuild, playwright-core as pinned in replay/web/package-lock.json)")
add_custom_command(OUTPUT ${out}/replay.bundle.js
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/src/replay.js ${out}/src/replay.js
  COMMAND ${out}/node_modules/.bin/esbuild src/replay.js --bundle --format=iife --minify --log-level=warning
          --outfile=replay.bundle.js
  WORKING_DIRECTORY ${out}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/replay.js ${out}/node_modules/.package-lock.json
  COMMENT "replay page: esbuild bundles three.js and src/replay.js into replay.bundle.js")
add_custom_target(emusim_replay_bundle ALL DEPENDS ${out}/replay.bundle.js)

# Installed beside the models: share/emusim/replay (ReplayPage::findAssets looks there first).
install(FILES ${out}/replay.html.in ${out}/replay.bundle.js ${out}/chromium.mjs ${out}/render_video.mjs
        ${out}/package.json DESTINATION ${CMAKE_INSTALL_DATADIR}/emusim/replay)
install(DIRECTORY ${out}/node_modules/playwright-core DESTINATION ${CMAKE_INSTALL_DATADIR}/emusim/replay/node_modules
        USE_SOURCE_PERMISSIONS)
# The install set (emusim_install_set, made last by the top CMakeLists) builds the bundle too.
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.19)
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL add_dependencies emusim_install_set emusim_replay_bundle)
endif()
