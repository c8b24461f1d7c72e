add_executable(tracker_tests
  MotionCsvTest.cpp
  TrackerMathTest.cpp
  TrackerDrawnTest.cpp
  TrackerInputTest.cpp
  FrameSourceTest.cpp
  DrawnScene.cpp
)
target_link_libraries(tracker_tests PRIVATE handdrive_tracker opencv_videoio GTest::gtest_main handdrive_warnings)
gtest_discover_tests(tracker_tests)

# End-to-end runs on the synthetic driver set (needs tools/synth).
add_executable(tracker_synthetic_tests TrackerSyntheticTest.cpp)
target_link_libraries(tracker_synthetic_tests PRIVATE handdrive_tracker handdrive_synth GTest::gtest_main handdrive_warnings)
gtest_discover_tests(tracker_synthetic_tests DISCOVERY_TIMEOUT 30)
