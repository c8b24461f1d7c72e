add_executable(sim_tests
  ControlsTest.cpp
)
target_link_libraries(sim_tests PRIVATE handdrive_sim GTest::gtest_main handdrive_warnings)
gtest_discover_tests(sim_tests)
