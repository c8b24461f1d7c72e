# handdrive: the application. The only target that links everything.
add_executable(handdrive
  main.cpp
  TrackCommand.cpp
  DriveCommand.cpp DriveSession.cpp
  ViewCommand.cpp
  PlayCommand.cpp
  GameLoop.cpp
  VideoRecorder.cpp
)
target_include_directories(handdrive PRIVATE ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(handdrive PRIVATE handdrive_sim handdrive_tracker handdrive_input handdrive_render handdrive_platform opencv_core opencv_imgproc opencv_videoio PkgConfig::EPOXY glfw CLI11::CLI11 handdrive_warnings)
target_compile_definitions(handdrive PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")
