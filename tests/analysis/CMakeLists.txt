# C++ tests of the analysis library (the end-to-end tests of the programs are the pytest files).
add_executable(analysis_tests
  test_hypergeometric.cpp test_holes.cpp test_dump_reader.cpp test_rigidity_matrix.cpp
  test_scattering_function.cpp test_elastic_moduli.cpp test_elastic_modes.cpp)
target_link_libraries(analysis_tests PRIVATE cohesive_disk_analysis GTest::gtest_main)
target_compile_definitions(analysis_tests PRIVATE
  ANALYSIS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(analysis_tests TEST_PREFIX "analysis.")
