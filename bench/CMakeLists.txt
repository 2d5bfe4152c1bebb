# bench/mpi_exchange.cpp: the MPI transport's exchange time against message size (bench/README.md)
add_executable(cd-bench-mpi-exchange mpi_exchange.cpp)
target_link_libraries(cd-bench-mpi-exchange PRIVATE MPI::MPI_CXX)
target_compile_options(cd-bench-mpi-exchange PRIVATE -Wall -Wextra)
