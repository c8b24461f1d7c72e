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

# The live pipeline's threads from a short synthetic video, in real time: snapshots, the failsafe
# when the source ends, the keyboard taking over, stop(). Behaviour only, with generous time bounds.
add_executable(app_live_tests LivePipelineTest.cpp)
target_link_libraries(app_live_tests PRIVATE handdrive_app GTest::gtest_main handdrive_warnings)
target_compile_definitions(app_live_tests PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(app_live_tests PROPERTIES LABELS live DISCOVERY_TIMEOUT 30)
