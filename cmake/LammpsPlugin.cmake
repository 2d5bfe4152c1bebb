# Interface target `lammps_headers`: what a plugin needs to compile against a LAMMPS source tree.
# The plugin does not link liblammps: the symbols come from the lmp executable that loads it.
set(LAMMPS_SOURCE_DIR "$ENV{LAMMPS_SOURCE_DIR}" CACHE PATH "LAMMPS source tree (holds src/lammps.h)")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/lammps.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR='${LAMMPS_SOURCE_DIR}' has no src/lammps.h; "
                      "run tools/lammps.sh or point it at your LAMMPS source tree")
endif()
set(LAMMPS_ROOT "$ENV{LAMMPS_ROOT}" CACHE PATH "LAMMPS build or install folder (holds lmp)")

file(STRINGS "${LAMMPS_SOURCE_DIR}/src/version.h" _lmp_version_line REGEX "LAMMPS_VERSION")
string(REGEX REPLACE ".*\"(.*)\".*" "\\1" LAMMPS_BUILT_VERSION "${_lmp_version_line}")
message(STATUS "Building cohesive-disk against LAMMPS ${LAMMPS_BUILT_VERSION} in ${LAMMPS_SOURCE_DIR}")

find_package(MPI REQUIRED COMPONENTS CXX)
add_library(lammps_headers INTERFACE)
target_include_directories(lammps_headers INTERFACE "${LAMMPS_SOURCE_DIR}/src")
target_compile_definitions(lammps_headers INTERFACE LAMMPS_SMALLBIG)
target_link_libraries(lammps_headers INTERFACE MPI::MPI_CXX)

# The lmp executable that loads the plugin: an install tree (bin/lmp) or a build tree (lmp).
find_program(LAMMPS_EXECUTABLE NAMES lmp lmp_mpi PATHS "${LAMMPS_ROOT}/bin" "${LAMMPS_ROOT}"
  NO_DEFAULT_PATH)
if(NOT LAMMPS_EXECUTABLE)
  message(FATAL_ERROR "No lmp executable in LAMMPS_ROOT='${LAMMPS_ROOT}' (bin/lmp or lmp)")
endif()
include(${PROJECT_SOURCE_DIR}/cmake/LammpsPython.cmake)
configure_file(${PROJECT_SOURCE_DIR}/cmake/env.sh.in ${PROJECT_BINARY_DIR}/env.sh @ONLY)
