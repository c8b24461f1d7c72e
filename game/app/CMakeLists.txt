# handdrive: the application. The only target that links everything.
add_executable(handdrive
  main.cpp
  TrackCommand.cpp
)
target_link_libraries(handdrive PRIVATE handdrive_sim handdrive_tracker opencv_videoio CLI11::CLI11 handdrive_warnings)
target_compile_definitions(handdrive PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")
