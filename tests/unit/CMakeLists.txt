# Unit tests of the interaction law: header-only, no LAMMPS needed.
add_executable(test_contact_law test_contact_law.cpp)
target_include_directories(test_contact_law PRIVATE ${PROJECT_SOURCE_DIR}/src
  ${PROJECT_SOURCE_DIR}/src/PAIR_COHESIVE_DISK)
target_link_libraries(test_contact_law PRIVATE GTest::gtest_main)
gtest_discover_tests(test_contact_law)
