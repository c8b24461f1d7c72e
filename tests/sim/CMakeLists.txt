add_executable(sim_tests
  ControlsTest.cpp
  PhysicsSanityTest.cpp
)
target_link_libraries(sim_tests PRIVATE handdrive_sim GTest::gtest_main handdrive_warnings)
target_compile_definitions(sim_tests PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")
gtest_discover_tests(sim_tests)
