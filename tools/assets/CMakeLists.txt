# Procedural asset generators. Their output is committed under assets/ (kept small); rerun with
#   build/tools/assets/generate_car assets/models/car.glb
#   build/tools/assets/generate_track assets/tracks/<name>.json assets/models/<name>.glb
add_executable(generate_car GenerateCar.cpp)
target_link_libraries(generate_car PRIVATE handdrive_render handdrive_warnings)

# The circuit scene is built from the simulation's Track, so what you see is what the car drives on.
add_library(handdrive_trackmesh STATIC TrackMesh.cpp)
target_include_directories(handdrive_trackmesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handdrive_trackmesh PUBLIC handdrive_render handdrive_sim PRIVATE handdrive_warnings)
add_executable(generate_track GenerateTrack.cpp)
target_link_libraries(generate_track PRIVATE handdrive_trackmesh handdrive_warnings)
