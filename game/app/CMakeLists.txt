# handdrive: the application. The only target that links everything.
add_executable(handdrive
  main.cpp
  DriveCommand.cpp DriveSession.cpp
)
target_link_libraries(handdrive PRIVATE handdrive_sim handdrive_tracker CLI11::CLI11 handdrive_warnings)
target_compile_definitions(handdrive PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")
