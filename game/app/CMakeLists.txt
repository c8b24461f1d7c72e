# handdrive_app_overlay: drawing on the camera picture (OpenCV) for the picture-in-picture, apart from
# the rest of the application so that its test links it alone.
add_library(handdrive_app_overlay GestureOverlay.cpp)
target_include_directories(handdrive_app_overlay PUBLIC ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(handdrive_app_overlay PUBLIC handdrive_tracker handdrive_sim opencv_core PRIVATE opencv_imgproc handdrive_warnings)

# handdrive_app: the application's pieces (subcommands, game loops, the gesture pipeline), in a
# library so tests can drive them; the executable is main.cpp alone. The only code that links
# everything.
add_library(handdrive_app STATIC
  TrackCommand.cpp
  DriveCommand.cpp DriveSession.cpp
  ViewCommand.cpp
  PlayCommand.cpp
  GameLoop.cpp
  VideoRecorder.cpp
  DemoDriver.cpp
  GestureSource.cpp
  GestureDrive.cpp
  CalibrateCommand.cpp
  LivePipeline.cpp
  LiveGame.cpp
  TrackingViews.cpp
  GestureSetup.cpp
  NetworkDrive.cpp
  MotionRecording.cpp MotionRecorder.cpp
  ReplayCommand.cpp
  PeerLink.cpp
  PeerReplay.cpp
)
target_include_directories(handdrive_app PUBLIC ${CMAKE_SOURCE_DIR}/game ${CMAKE_SOURCE_DIR})
target_link_libraries(handdrive_app
  PUBLIC handdrive_sim handdrive_tracker handdrive_gesture handdrive_synth handdrive_input handdrive_render handdrive_platform
         handdrive_app_overlay handdrive_net opencv_core opencv_imgproc opencv_videoio PkgConfig::EPOXY glfw CLI11::CLI11
  PRIVATE handdrive_warnings)
target_compile_definitions(handdrive_app PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")

add_executable(handdrive main.cpp)
target_link_libraries(handdrive PRIVATE handdrive_app handdrive_warnings)
target_compile_definitions(handdrive PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")
