# emusim::foundation: what every emusim library shares (errors, the tools' main(), CSV and
# OpenSim .sto/.mot tables, atomic file output, number formatting, units, the models-folder
# lookup). No Simbody, no suit, no astronaut. A shared library: ModelFiles.cpp finds the
# installed models folder relative to the library's own file (relocatable install).
emusim_add_library(foundation
  SOURCES
    src/CommandLine.cpp
    src/ConsoleTable.cpp
    src/CsvTable.cpp
    src/FileChecksum.cpp
    src/FileOutput.cpp
    src/FolderLock.cpp
    src/OutputFolder.cpp
    src/Progress.cpp
    src/QuantityTable.cpp
    src/ShippedFiles.cpp
    src/ModelFiles.cpp
    src/NumberFormat.cpp
    src/PythonScripts.cpp
    src/StorageTable.cpp
    src/TextFile.cpp
    src/Version.cpp
  SHARED)
target_compile_definitions(emusim_foundation PRIVATE
  EMUSIM_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  EMUSIM_LIBDIR_TO_MODELS="${EMUSIM_LIBDIR_TO_MODELS}"
  EMUSIM_PYTHON_INTERPRETER="${EMUSIM_PYTHON}")
target_link_libraries(emusim_foundation PRIVATE ${CMAKE_DL_LIBS})

# The programs' command line (CommandLine.h) is CLI11, header-only: Debian's libcli11-dev.
find_path(EMUSIM_CLI11_INCLUDE_DIR CLI/CLI.hpp)
if(NOT EMUSIM_CLI11_INCLUDE_DIR)
  message(FATAL_ERROR "CLI11 (CLI/CLI.hpp) not found: install Debian's package libcli11-dev "
                      "(cmake/install_packages.sh installs it)")
endif()
target_include_directories(emusim_foundation SYSTEM PUBLIC $<BUILD_INTERFACE:${EMUSIM_CLI11_INCLUDE_DIR}>)

# emusim/foundation/Version.h: generated into the build tree, installed beside the other headers.
set(EMUSIM_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
configure_file(include/emusim/foundation/Version.h.in ${EMUSIM_GENERATED_INCLUDE}/emusim/foundation/Version.h @ONLY)
target_include_directories(emusim_foundation PUBLIC $<BUILD_INTERFACE:${EMUSIM_GENERATED_INCLUDE}>)
install(FILES ${EMUSIM_GENERATED_INCLUDE}/emusim/foundation/Version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/emusim/foundation)
