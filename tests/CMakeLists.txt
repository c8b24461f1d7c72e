# Every test is registered with CTest; all run headless.
add_subdirectory(sim)
add_subdirectory(tracker)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(synth)
