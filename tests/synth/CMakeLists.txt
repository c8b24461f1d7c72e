add_executable(synth_tests
  AccuracyScoreTest.cpp
  CamShiftBaselineTest.cpp
  FaceDetectabilityTest.cpp
  ScoreCliTest.cpp
  SyntheticDriverTest.cpp
  SynthCliTest.cpp
)
target_include_directories(synth_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(synth_tests PRIVATE handdrive_synth handdrive_synth_tools handdrive_tracker opencv_imgproc opencv_objdetect GTest::gtest_main handdrive_warnings)
target_compile_definitions(synth_tests PRIVATE
  HANDDRIVE_SYNTH_EXE="$<TARGET_FILE:handdrive-synth>"
  HANDDRIVE_SCORE_EXE="$<TARGET_FILE:handdrive-score>")
add_dependencies(synth_tests handdrive-synth handdrive-score)
gtest_discover_tests(synth_tests)

# The generator performing a given drive: the telemetry reader, the performer, and
# `handdrive-synth --perform` on a drive made by `handdrive drive --autopilot`.
add_executable(synth_perform_tests PerformTest.cpp)
target_include_directories(synth_perform_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(synth_perform_tests PRIVATE handdrive_synth_perform handdrive_tracker GTest::gtest_main handdrive_warnings)
target_compile_definitions(synth_perform_tests PRIVATE
  HANDDRIVE_SYNTH_EXE="$<TARGET_FILE:handdrive-synth>"
  HANDDRIVE_EXE="$<TARGET_FILE:handdrive>"
  HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(synth_perform_tests handdrive-synth handdrive)
gtest_discover_tests(synth_perform_tests)

# The real test set's manifest and labels (tools/bench/RealSet), and the committed set itself.
add_executable(real_set_tests RealSetTest.cpp)
target_link_libraries(real_set_tests PRIVATE handdrive_real_set handdrive_tracker opencv_imgcodecs opencv_videoio GTest::gtest_main handdrive_warnings)
target_compile_definitions(real_set_tests PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(real_set_tests)
