# One plugin file registering every style of the package.
file(GLOB PAIR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/PAIR_COHESIVE_DISK/*.cpp)
file(GLOB FIX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/FIX_PR_BARO/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/FIX_NVE_DISK/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/FIX_VISCOUS_DISK/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/FIX_COHESIVE_CONTACTS/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/COMPUTE_COHESIVE_AGGREGATES/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/COMPUTE_COHESIVE_EQUILIBRIUM/*.cpp)

# The hot loops built twice, for any x86-64 and for AVX2, chosen at run time (cohesive_disk_hot.h)
option(COHESIVE_DISK_AVX2 "Build the hot loops also for AVX2, chosen at run time (x86-64)" ON)
set(COHESIVE_DISK_AVX2_VARIANT OFF)
if(COHESIVE_DISK_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$"
   AND CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang)$")
  set(COHESIVE_DISK_AVX2_VARIANT ON)
endif()
message(STATUS "cohesive-disk: hot loops also built for AVX2: ${COHESIVE_DISK_AVX2_VARIANT}")

function(add_cohesive_disk_plugin target expected_version output_dir)
  add_library(${target} MODULE cohesivediskplugin.cpp ${PAIR_SOURCES} ${FIX_SOURCES})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/PAIR_COHESIVE_DISK ${CMAKE_CURRENT_SOURCE_DIR}/FIX_PR_BARO
    ${CMAKE_CURRENT_SOURCE_DIR}/FIX_NVE_DISK ${CMAKE_CURRENT_SOURCE_DIR}/FIX_VISCOUS_DISK
    ${CMAKE_CURRENT_SOURCE_DIR}/FIX_COHESIVE_CONTACTS
    ${CMAKE_CURRENT_SOURCE_DIR}/COMPUTE_COHESIVE_AGGREGATES
    ${CMAKE_CURRENT_SOURCE_DIR}/COMPUTE_COHESIVE_EQUILIBRIUM)
  target_link_libraries(${target} PRIVATE lammps_headers)
  target_compile_definitions(${target} PRIVATE
    COHESIVE_DISK_EXPECTED_LAMMPS_VERSION="${expected_version}")
  # no errno from sqrt: lets the compiler keep the square roots of the pair kernel inline;
  # no contraction of a*b+c into a fused multiply-add: the same arithmetic in both builds of the
  # hot loops (cohesive_disk_hot.h) and under any -march
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter -fno-math-errno
    -ffp-contract=off)
  if(COHESIVE_DISK_AVX2_VARIANT)
    target_compile_definitions(${target} PRIVATE COHESIVE_DISK_AVX2_VARIANT)
  endif()
  set_target_properties(${target} PROPERTIES PREFIX "" SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY ${output_dir} LINK_FLAGS "-rdynamic")
endfunction()

add_cohesive_disk_plugin(cohesivediskplugin "${LAMMPS_BUILT_VERSION}" ${PROJECT_BINARY_DIR})
# The same plugin built for a LAMMPS version that does not exist: the tests check it is refused.
# It stays out of build/ itself, which LAMMPS_PLUGIN_PATH makes lmp autoload.
if(COHESIVE_DISK_TESTS)
  add_cohesive_disk_plugin(cohesivediskplugin_wrongversion "1 Jan 1970"
    ${PROJECT_BINARY_DIR}/test-plugins)
endif()
