# Procedural asset generators. Their output is committed under assets/ (kept small); rerun with
#   build/tools/assets/generate_car assets/models/car.glb
#   build/tools/assets/generate_track assets/tracks/<name>.json assets/models/<name>.glb
add_executable(generate_car GenerateCar.cpp)
target_link_libraries(generate_car PRIVATE handdrive_render handdrive_warnings)
