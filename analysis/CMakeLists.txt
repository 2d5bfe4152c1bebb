# Post-processors (issue 5): the analysis library and its command-line front ends
# cd-rigidity, cd-forces, cd-structure, cd-elastic (issue 15). Needs Eigen3, Spectra (header-only,
# Debian's libspectra-dev), SuiteSparse (SPQR, CHOLMOD), FFTW3 and nlohmann_json; Debian ships no
# CMake config for SuiteSparse, hence find_library/find_path.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(spectra REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_path(SUITESPARSE_INCLUDE_DIR SuiteSparseQR.hpp PATH_SUFFIXES suitesparse REQUIRED)
find_library(SPQR_LIBRARY spqr REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)

add_library(cohesive_disk_analysis STATIC
  lib/state.cpp lib/dump_reader.cpp lib/sparse_linear_algebra.cpp lib/rigidity_matrix.cpp
  lib/force_statistics.cpp lib/histogram.cpp lib/solid_indicator.cpp lib/scattering_function.cpp
  lib/hypergeometric.cpp lib/fractal_fit.cpp lib/disk_self_scattering.cpp lib/holes.cpp lib/result_json.cpp
  lib/spectrum_csv.cpp lib/structure_analysis.cpp lib/command_line.cpp
  lib/ldlt_factorization.cpp lib/stiffness_rows.cpp lib/prestress_stiffness.cpp
  lib/elastic_moduli.cpp lib/vibrational_modes.cpp lib/mode_csv.cpp lib/stiffness_options.cpp)
target_include_directories(cohesive_disk_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib)
target_include_directories(cohesive_disk_analysis SYSTEM PRIVATE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(cohesive_disk_analysis
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE Eigen3::Eigen Spectra::Spectra PkgConfig::FFTW3 ${SPQR_LIBRARY} ${CHOLMOD_LIBRARY}
          ${SUITESPARSE_CONFIG_LIBRARY})
target_compile_options(cohesive_disk_analysis PRIVATE -Wall -Wextra)
set_target_properties(cohesive_disk_analysis PROPERTIES POSITION_INDEPENDENT_CODE ON)

foreach(program rigidity forces structure elastic)
  add_executable(cd-${program} cli/cd_${program}.cpp)
  target_link_libraries(cd-${program} PRIVATE cohesive_disk_analysis)
  target_compile_options(cd-${program} PRIVATE -Wall -Wextra)
endforeach()
