# handdrive_common: small helpers that several game modules share and that belong to none of them
# (sim, input, gesture and render's shader loader all read their data files through readTextFile).
# Standard library only, so any module may link it without pulling anything else in.
add_library(handdrive_common
  TextFile.cpp
)
target_include_directories(handdrive_common PUBLIC ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(handdrive_common PRIVATE handdrive_warnings)
