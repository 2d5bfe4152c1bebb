# cohesive-disk: a LAMMPS plugin package for 2D cohesive powders, and its post-processors.
cmake_minimum_required(VERSION 3.16)
# the version is kept in one place, the Python package's _version.py: the package's metadata
# (pyproject.toml), the plugin (printed at `plugin load`) and the programs' --version read it
file(STRINGS analysis/python/cohesive_disk/_version.py cohesive_disk_version_line
     REGEX "^__version__ = \"[0-9.]+\"$")
string(REGEX MATCH "[0-9.]+" cohesive_disk_version "${cohesive_disk_version_line}")
project(cohesive_disk VERSION ${cohesive_disk_version} LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Build out of source: cmake -S . -B build")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(COHESIVE_DISK_PLUGIN "Build the LAMMPS plugin (needs LAMMPS_SOURCE_DIR)" ON)
option(COHESIVE_DISK_TESTS "Build the C++ unit tests" ON)
option(COHESIVE_DISK_BENCH_PROBES
       "Build the benchmarks' machine probes (bench/: cd-bench-mpi-exchange, libcd-mpi-calls.so, cd-bench-core-latency)" OFF)

enable_testing()

if(COHESIVE_DISK_PLUGIN)
  include(cmake/LammpsPlugin.cmake)
  add_subdirectory(src)
  set_property(SOURCE src/cohesivediskplugin.cpp DIRECTORY src APPEND PROPERTY
               COMPILE_DEFINITIONS COHESIVE_DISK_VERSION="${PROJECT_VERSION}")
endif()
if(COHESIVE_DISK_BENCH_PROBES)
  add_subdirectory(bench)
endif()
add_subdirectory(analysis)
set_property(SOURCE analysis/lib/command_line.cpp DIRECTORY analysis APPEND PROPERTY
             COMPILE_DEFINITIONS COHESIVE_DISK_VERSION="${PROJECT_VERSION}")
if(COHESIVE_DISK_TESTS)
  add_subdirectory(tests)
endif()
