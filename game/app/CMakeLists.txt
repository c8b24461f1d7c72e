# handdrive_app_overlay: drawing on the camera picture (OpenCV) for the picture-in-picture, apart from
# the executable so that its test links it without the rest of the application.
add_library(handdrive_app_overlay GestureOverlay.cpp)
target_include_directories(handdrive_app_overlay PUBLIC ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(handdrive_app_overlay PUBLIC handdrive_tracker handdrive_sim opencv_core PRIVATE opencv_imgproc handdrive_warnings)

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
target_link_libraries(handdrive PRIVATE handdrive_app_overlay handdrive_sim handdrive_tracker handdrive_render handdrive_trackmesh opencv_core opencv_imgproc opencv_videoio PkgConfig::EPOXY glfw CLI11::CLI11 handdrive_warnings)
target_compile_definitions(handdrive PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")
