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

# The gesture game end to end through the executable.
set(app_out ${CMAKE_BINARY_DIR}/test_out/app)
file(MAKE_DIRECTORY ${app_out})
# Headless: the demo driver's hands drive, recorded with the picture-in-picture and the virtual person.
add_test(NAME app_drive_demo_recorded
  COMMAND handdrive drive --headless --input demo --duration 3 --width 320 --height 180 --fps 10
          --record ${app_out}/demo.mp4 --telemetry ${app_out}/demo.csv)
set_tests_properties(app_drive_demo_recorded PROPERTIES PASS_REGULAR_EXPRESSION "90 frames from demo tracked")
# The live pipeline's threads in a real window, the demo driving.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME app_play_demo_window_xvfb
    COMMAND ${XVFB_RUN} -a $<TARGET_FILE:handdrive> play --input demo --max-frames 30 --width 640 --height 360 --no-vsync --latency)
  set_tests_properties(app_play_demo_window_xvfb PROPERTIES ENVIRONMENT "${HANDDRIVE_WINDOW_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "play: 30 frames" TIMEOUT 90)
endif()
# A bad camera is one line.
add_test(NAME app_drive_missing_camera_is_one_line
  COMMAND handdrive drive --headless --input camera:7 --duration 1)
set_tests_properties(app_drive_missing_camera_is_one_line PROPERTIES WILL_FAIL TRUE)
add_test(NAME app_drive_missing_camera_message
  COMMAND handdrive drive --headless --input camera:7 --duration 1)
set_tests_properties(app_drive_missing_camera_message PROPERTIES PASS_REGULAR_EXPRESSION "^drive: --input: input 'camera:7': no camera with index 7 could be opened\n$")

# `handdrive drive --input FILE` as a user runs it: a video of a performed drive
# (`handdrive-synth --perform`), twice for determinism, and the inputs that go wrong; the same drive
# recorded with --record-motion and replayed byte for byte, and damaged recordings.
add_executable(app_input_file_tests DriveInputFileTest.cpp ReplayTest.cpp)
target_include_directories(app_input_file_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(app_input_file_tests PRIVATE handdrive_synth_perform GTest::gtest_main handdrive_warnings)
target_compile_definitions(app_input_file_tests PRIVATE
  HANDDRIVE_EXE="$<TARGET_FILE:handdrive>"
  HANDDRIVE_SYNTH_EXE="$<TARGET_FILE:handdrive-synth>"
  HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(app_input_file_tests handdrive handdrive-synth)
gtest_discover_tests(app_input_file_tests PROPERTIES LABELS e2e)

# The live pipeline's threads from a short synthetic video, in real time: snapshots, the failsafe
# when the source ends, the keyboard taking over, stop(). Behaviour only, with generous time bounds.
add_executable(app_live_tests LivePipelineTest.cpp)
target_link_libraries(app_live_tests PRIVATE handdrive_app GTest::gtest_main handdrive_warnings)
target_compile_definitions(app_live_tests PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(app_live_tests PROPERTIES LABELS live DISCOVERY_TIMEOUT 30)

# The motion recording's text (record and replay): round trips, damage, strict numbers; the peer
# car fed from another drive's telemetry (PeerReplay, peerDisplay).
add_executable(app_motion_recording_tests MotionRecordingTest.cpp PeerReplayTest.cpp)
target_link_libraries(app_motion_recording_tests PRIVATE handdrive_app GTest::gtest_main handdrive_warnings)
target_compile_definitions(app_motion_recording_tests PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(app_motion_recording_tests)

# --peer-replay through the executable: the peer's lap and gap, the peer car in a headless
# screenshot, a bad file.
add_executable(app_peer_tests PeerDriveTest.cpp)
target_include_directories(app_peer_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(app_peer_tests PRIVATE handdrive_app GTest::gtest_main handdrive_warnings)
target_compile_definitions(app_peer_tests PRIVATE HANDDRIVE_EXE="$<TARGET_FILE:handdrive>" HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(app_peer_tests handdrive)
gtest_discover_tests(app_peer_tests PROPERTIES LABELS headless)

# --record-motion records drives with the hands; elsewhere it says so in one line instead of ignoring it.
add_test(NAME app_record_motion_needs_hands
  COMMAND handdrive drive --headless --autopilot --duration 1 --record-motion ${app_out}/autopilot.rec)
set_tests_properties(app_record_motion_needs_hands PROPERTIES PASS_REGULAR_EXPRESSION "^drive: --record-motion records drives with the hands")

# --peer on loopback (fixed ports 39441-39442, so serial).
add_executable(app_peer_link_tests PeerLinkTest.cpp)
target_include_directories(app_peer_link_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(app_peer_link_tests PRIVATE handdrive_app GTest::gtest_main handdrive_warnings)
gtest_discover_tests(app_peer_link_tests PROPERTIES LABELS net RUN_SERIAL TRUE)
# --peer on the command line: in a window it opens the link and says so; a headless drive with
# nothing to show refuses it in one line.
if(XVFB_RUN)
  add_test(NAME app_play_peer_window_xvfb
    COMMAND ${XVFB_RUN} -a $<TARGET_FILE:handdrive> play --autopilot --peer 127.0.0.1:39443 --peer-port 39444
            --max-frames 20 --width 320 --height 180 --no-vsync)
  set_tests_properties(app_play_peer_window_xvfb PROPERTIES ENVIRONMENT "${HANDDRIVE_WINDOW_TEST_ENVIRONMENT}"
    PASS_REGULAR_EXPRESSION "peer: sending the car to udp 127.0.0.1:39443.*listening on UDP 127.0.0.1:39444" TIMEOUT 90 LABELS net RUN_SERIAL TRUE)
endif()
add_test(NAME app_drive_peer_needs_pictures
  COMMAND handdrive drive --headless --autopilot --duration 1 --peer 127.0.0.1:39443)
set_tests_properties(app_drive_peer_needs_pictures PROPERTIES PASS_REGULAR_EXPRESSION "^drive: --peer needs a window")
