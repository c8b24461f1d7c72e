# handdrive_common: small helpers that several game modules share and that belong to none of them
# (sim, input, gesture and render's shader loader all read their data files through readTextFile;
# the JSON loaders parse through JsonFile, the one guarded JSON parser, and check their fields with
# JsonFields). The standard library and nlohmann-json only.
add_library(handdrive_common
  TextFile.cpp
  JsonFile.cpp
  JsonFields.cpp
  Printable.cpp
)
target_include_directories(handdrive_common PUBLIC ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(handdrive_common PUBLIC nlohmann_json::nlohmann_json PRIVATE handdrive_warnings)
