# Render module tests. Unit tests need no GL; the headless tests create an EGL surfaceless context
# (Mesa llvmpipe on machines without a GPU) and check what a person would see by pixel statistics.
add_executable(render_unit_tests
  CameraTest.cpp
  CarPoseTest.cpp
  GamepadMappingTest.cpp
  GltfLoaderTest.cpp
  HudFormatTest.cpp
  InputConfigTest.cpp
  KeyboardDriverTest.cpp
  MeshBuilderTest.cpp
  ShaderLogTest.cpp
  TrackMeshTest.cpp
  VirtualPersonTest.cpp
)
target_link_libraries(render_unit_tests PRIVATE handdrive_render handdrive_input GTest::gtest_main handdrive_warnings)
target_compile_definitions(render_unit_tests PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(render_unit_tests)

add_executable(render_headless_tests
  HeadlessRenderTest.cpp
  HeadlessOverlayTest.cpp
)
target_link_libraries(render_headless_tests PRIVATE handdrive_render PkgConfig::EPOXY GTest::gtest_main handdrive_warnings)
target_compile_definitions(render_headless_tests PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(render_headless_tests PROPERTIES LABELS headless)

# End-to-end runs of the executable.
set(render_out ${CMAKE_BINARY_DIR}/test_out/render)
add_test(NAME render_play_headless_screenshot_and_video
  COMMAND handdrive play --headless --width 320 --height 180 --duration 2 --fps 10
          --screenshot 1.5:${render_out}/play_1.5.png --record ${render_out}/play.mp4)
set_tests_properties(render_play_headless_screenshot_and_video PROPERTIES
  PASS_REGULAR_EXPRESSION "t=1.50 s -> .*play_1.5.png.*wrote .*play.mp4 \\(21 frames at 10.0 fps")
add_test(NAME render_view_car_screenshot
  COMMAND handdrive view ${CMAKE_SOURCE_DIR}/assets/models/car.glb --screenshot ${render_out}/car.png --width 320 --height 180)
set_tests_properties(render_view_car_screenshot PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*car.png \\(320x180")
add_test(NAME render_view_missing_file_is_one_line
  COMMAND handdrive view ${render_out}/does_not_exist.glb --screenshot ${render_out}/x.png)
set_tests_properties(render_view_missing_file_is_one_line PROPERTIES WILL_FAIL TRUE)
add_test(NAME render_play_bad_screenshot_spec
  COMMAND handdrive play --headless --screenshot nonsense.png)
set_tests_properties(render_play_bad_screenshot_spec PROPERTIES WILL_FAIL TRUE)
# The real GLFW window path, under a virtual X server when one is available.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME render_play_window_xvfb
    COMMAND ${XVFB_RUN} -a $<TARGET_FILE:handdrive> play --autopilot --max-frames 30 --width 640 --height 360 --no-vsync)
  set_tests_properties(render_play_window_xvfb PROPERTIES ENVIRONMENT "${HANDDRIVE_WINDOW_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "play: 30 frames" TIMEOUT 60)
  add_test(NAME render_view_window_xvfb
    COMMAND ${XVFB_RUN} -a $<TARGET_FILE:handdrive> view ${CMAKE_SOURCE_DIR}/assets/models/car.glb --max-frames 10 --width 480 --height 270)
  set_tests_properties(render_view_window_xvfb PROPERTIES ENVIRONMENT "${HANDDRIVE_WINDOW_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "view: closed after 10 frames" TIMEOUT 60)
endif()
# The issue's example: the frame at t = 5 s of a headless autopilot drive, with telemetry beside it.
add_test(NAME render_drive_headless_autopilot_screenshot
  COMMAND handdrive drive --headless --autopilot --duration 6 --width 320 --height 180
          --screenshot 5:${render_out}/drive_5s.png --telemetry ${render_out}/drive.csv)
set_tests_properties(render_drive_headless_autopilot_screenshot PROPERTIES PASS_REGULAR_EXPRESSION "t=5.00 s -> .*drive_5s.png")
add_test(NAME render_drive_window_without_display_is_one_line
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:handdrive> drive --autopilot --duration 1)
set_tests_properties(render_drive_window_without_display_is_one_line PROPERTIES
  PASS_REGULAR_EXPRESSION "drive: no display \\\\(DISPLAY is unset\\\\); expected --headless")
