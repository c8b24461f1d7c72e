# Application tests: the gesture pipeline end to end (synthetic driver -> tracker -> gestures ->
# simulation), headless, no camera.
add_executable(app_tests GestureLapTest.cpp)
target_link_libraries(app_tests PRIVATE handdrive_app GTest::gtest_main handdrive_warnings)
target_compile_definitions(app_tests PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(app_tests PROPERTIES LABELS e2e DISCOVERY_TIMEOUT 30)

# Application-side drawing: the gesture overlay on the camera picture (OpenCV, no GL), and the whole
# tracking view (that picture in the scene's corner plus the virtual person) rendered headless, from
# a drawn picture and from the demo driver through the tracker and the gestures.
add_executable(app_overlay_tests GestureOverlayTest.cpp)
target_link_libraries(app_overlay_tests PRIVATE handdrive_app_overlay opencv_imgproc GTest::gtest_main handdrive_warnings)
gtest_discover_tests(app_overlay_tests)

add_executable(app_tracking_view_tests TrackingViewTest.cpp)
target_link_libraries(app_tracking_view_tests PRIVATE handdrive_app GTest::gtest_main handdrive_warnings)
target_compile_definitions(app_tracking_view_tests PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(app_tracking_view_tests PROPERTIES LABELS headless)

# `handdrive drive --input FILE` as a user runs it: a video of a performed drive
# (`handdrive-synth --perform`), twice for determinism, and the inputs that go wrong.
add_executable(app_input_file_tests DriveInputFileTest.cpp)
target_include_directories(app_input_file_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(app_input_file_tests PRIVATE handdrive_synth_perform GTest::gtest_main handdrive_warnings)
target_compile_definitions(app_input_file_tests PRIVATE
  HANDDRIVE_EXE="$<TARGET_FILE:handdrive>"
  HANDDRIVE_SYNTH_EXE="$<TARGET_FILE:handdrive-synth>"
  HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(app_input_file_tests handdrive handdrive-synth)
gtest_discover_tests(app_input_file_tests PROPERTIES LABELS e2e)
