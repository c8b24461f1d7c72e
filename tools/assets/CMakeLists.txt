# Procedural asset generators. Their output is committed under assets/ (kept small); rerun with
#   build/tools/assets/generate_car assets/models/car.glb
#   build/tools/assets/generate_track assets/tracks/<name>.json assets/models/<name>.glb
add_executable(generate_car GenerateCar.cpp)
target_link_libraries(generate_car PRIVATE handdrive_render handdrive_warnings)

# The circuit scene is built from the simulation's Track (render/TrackMesh.h, in handdrive_render,
# which the game also uses at start for a track without a committed model), so what you see is what
# the car drives on.
add_executable(generate_track GenerateTrack.cpp)
target_link_libraries(generate_track PRIVATE handdrive_render handdrive_warnings)
