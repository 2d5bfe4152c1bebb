# The benchmarks' machine probes, built with -D COHESIVE_DISK_BENCH_PROBES=ON (off by default:
# nothing of the product needs them), or alone: cmake -S bench -B DIR && cmake --build DIR.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(cohesive_disk_bench_probes LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

# bench/mpi_exchange.cpp: the MPI transport's exchange time against message size (bench/README.md)
add_executable(cd-bench-mpi-exchange mpi_exchange.cpp)
target_link_libraries(cd-bench-mpi-exchange PRIVATE MPI::MPI_CXX)
target_compile_options(cd-bench-mpi-exchange PRIVATE -Wall -Wextra)

# bench/mpi_calls.cpp: MPI calls of a run counted and timed, loaded with LD_PRELOAD (bench/README.md)
add_library(cd-mpi-calls SHARED mpi_calls.cpp)
target_link_libraries(cd-mpi-calls PRIVATE MPI::MPI_CXX)
target_compile_options(cd-mpi-calls PRIVATE -Wall -Wextra)
set_target_properties(cd-mpi-calls PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# bench/core_latency.cpp: a cache line's round trip between two CPUs (bench/README.md)
add_executable(cd-bench-core-latency core_latency.cpp)
target_link_libraries(cd-bench-core-latency PRIVATE Threads::Threads)
target_compile_options(cd-bench-core-latency PRIVATE -Wall -Wextra)
