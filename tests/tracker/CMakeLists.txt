add_executable(tracker_tests
  MotionCsvTest.cpp
  FrameClockTest.cpp
  TrackerMathTest.cpp
  TrackerDrawnTest.cpp
  TrackerInputTest.cpp
  FrameSourceTest.cpp
  OpenCvErrorTest.cpp
  GridMorphologyTest.cpp
  GridResampleTest.cpp
  BodyAnchorsTest.cpp
  HandAcquisitionTest.cpp
  StaticBackgroundTest.cpp
  HandMotionTest.cpp
  PartMeasurementTest.cpp
  DrawnScene.cpp
)
target_link_libraries(tracker_tests PRIVATE handdrive_tracker opencv_videoio GTest::gtest_main handdrive_warnings)
gtest_discover_tests(tracker_tests)

# End-to-end runs on the synthetic driver set (synth/, scored by tools/synth).
add_executable(tracker_synthetic_tests TrackerSyntheticTest.cpp TrackerHeldOutTest.cpp)
target_link_libraries(tracker_synthetic_tests PRIVATE handdrive_tracker handdrive_synth handdrive_synth_tools GTest::gtest_main handdrive_warnings)
gtest_discover_tests(tracker_synthetic_tests DISCOVERY_TIMEOUT 30)

# `handdrive track` end to end: a short synthetic clip in, MotionCsv and overlay out; bad inputs
# give one clear line. (PASS_REGULAR_EXPRESSION checks the message; the exit status is 2 there.)
if(TARGET handdrive AND TARGET handdrive-synth)
  set(_clip ${CMAKE_CURRENT_BINARY_DIR}/track_cli_steering.avi)
  add_test(NAME track_cli_make_clip
           COMMAND handdrive-synth --scenario steering --size 160x120 --frames 20 --out ${_clip}
                   --truth ${CMAKE_CURRENT_BINARY_DIR}/track_cli_truth.csv)
  set_tests_properties(track_cli_make_clip PROPERTIES FIXTURES_SETUP track_cli_clip)
  add_test(NAME track_cli_runs
           COMMAND handdrive track --input ${_clip} --csv ${CMAKE_CURRENT_BINARY_DIR}/track_cli_out.csv
                   --overlay ${CMAKE_CURRENT_BINARY_DIR}/track_cli_overlay.avi)
  set_tests_properties(track_cli_runs PROPERTIES FIXTURES_REQUIRED track_cli_clip
                       PASS_REGULAR_EXPRESSION "20 frames from .*track_cli_steering.avi")
  add_test(NAME track_cli_missing_camera COMMAND handdrive track --input camera:97 --csv ${CMAKE_CURRENT_BINARY_DIR}/x.csv)
  set_tests_properties(track_cli_missing_camera PROPERTIES PASS_REGULAR_EXPRESSION "input 'camera:97': no camera with index 97")
  add_test(NAME track_cli_missing_file COMMAND handdrive track --input /nonexistent/v.avi --csv ${CMAKE_CURRENT_BINARY_DIR}/x.csv)
  set_tests_properties(track_cli_missing_file PROPERTIES PASS_REGULAR_EXPRESSION "no such video file")
  add_test(NAME track_cli_bad_size COMMAND handdrive track --input ${_clip} --size 640 --csv ${CMAKE_CURRENT_BINARY_DIR}/x.csv)
  set_tests_properties(track_cli_bad_size PROPERTIES FIXTURES_REQUIRED track_cli_clip PASS_REGULAR_EXPRESSION "--size '640': expected WxH")
endif()
