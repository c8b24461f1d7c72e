# Every test is registered with CTest; all run headless.
add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(gesture)
add_subdirectory(tracker)
add_subdirectory(render)
add_subdirectory(synth)
add_subdirectory(app)
add_subdirectory(net)
