# handdrive-label: draws hand-made MotionCsv labels (tests/data/real/) back onto their image or video
# frame, with a coordinate grid and zoom, so labels made by eye can be checked by eye.
add_executable(handdrive-label LabelMain.cpp)
target_include_directories(handdrive-label PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(handdrive-label PRIVATE handdrive_tracker opencv_imgproc opencv_imgcodecs opencv_videoio CLI11::CLI11 handdrive_warnings)
