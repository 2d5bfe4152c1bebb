# Python in build/: the interpreter the package is for, and LAMMPS's own Python module.
#
# build/bin/python3 links to COHESIVE_DISK_PYTHON (default /usr/bin/python3, Debian's, with
# numpy, scipy, matplotlib, pytest): build/env.sh puts build/bin first on PATH, so `python3`
# after `source build/env.sh` is the one the package and the examples were written for, not
# another one found first on PATH (pyenv's, without numpy).
#
# build/python/lammps/ is LAMMPS's Python module (`from lammps import lammps`) for the LAMMPS
# that loads the plugin and no other: symbolic links to the files of the source tree's
# python/lammps/ and to LAMMPS_ROOT's liblammps.so.  The module (core.py) loads liblammps.so
# by absolute path from its own folder when it finds it there, so a system liblammps (Debian's
# liblammps0) is never picked up; nothing is copied or installed.  build/env.sh puts build/python
# on PYTHONPATH.  (LAMMPS's `install-python` target would build a wheel with pip and install it
# into a site folder, which Debian's pip refuses for the system Python.)
set(COHESIVE_DISK_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Python interpreter of the package and the examples (build/bin/python3 links to it)")
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
file(CREATE_LINK "${COHESIVE_DISK_PYTHON}" "${PROJECT_BINARY_DIR}/bin/python3" SYMBOLIC)

find_library(LAMMPS_SHARED_LIBRARY NAMES liblammps.so PATHS "${LAMMPS_ROOT}/lib" "${LAMMPS_ROOT}"
  NO_DEFAULT_PATH)
set(COHESIVE_DISK_LAMMPS_PYTHON "")
set(_lammps_module "${LAMMPS_SOURCE_DIR}/python/lammps")
if(LAMMPS_SHARED_LIBRARY AND EXISTS "${_lammps_module}/core.py")
  set(_linked "${PROJECT_BINARY_DIR}/python/lammps")
  file(MAKE_DIRECTORY "${_linked}")
  file(GLOB _entries RELATIVE "${_lammps_module}" "${_lammps_module}/*")
  foreach(_entry IN LISTS _entries)
    if(NOT _entry STREQUAL "__pycache__")
      file(CREATE_LINK "${_lammps_module}/${_entry}" "${_linked}/${_entry}" SYMBOLIC)
    endif()
  endforeach()
  file(CREATE_LINK "${LAMMPS_SHARED_LIBRARY}" "${_linked}/liblammps.so" SYMBOLIC)
  set(COHESIVE_DISK_LAMMPS_PYTHON "${PROJECT_BINARY_DIR}/python")
  message(STATUS "LAMMPS Python module: ${_linked} (liblammps: ${LAMMPS_SHARED_LIBRARY})")
else()
  message(STATUS "LAMMPS Python module: not set up (no liblammps.so in LAMMPS_ROOT="
                 "'${LAMMPS_ROOT}' or no python/lammps in the source tree)")
endif()
