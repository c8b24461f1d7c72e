add_executable(tracker_tests
  MotionCsvTest.cpp
)
target_link_libraries(tracker_tests PRIVATE handdrive_tracker GTest::gtest_main handdrive_warnings)
gtest_discover_tests(tracker_tests)
