# Benchmarks: each prints a table. Targets for speed live here, never in timed unit tests.
# sim_bench (sim): simulation speed, one car on the default circuit driven by the autopilot.
add_executable(sim_bench SimBench.cpp)
# Links no OpenCV: it includes only the header-only command-line conventions of tools/synth/ToolCli.h.
target_link_libraries(sim_bench PRIVATE handdrive_sim CLI11::CLI11 handdrive_warnings)
target_include_directories(sim_bench PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(sim_bench PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")

# tracker_accuracy (synth): HandDrive's tracker vs the CamShift baseline on the synthetic set.
# HandDrive's tracker is always in it, linked by target name: a tracker that is missing or has
# moved is a configure or compile error, never a benchmark that quietly runs CamShift alone.
if(NOT TARGET handdrive_tracker)
  message(FATAL_ERROR "tools/bench: the handdrive_tracker target (tracker/CMakeLists.txt) is missing; "
                      "tracker_accuracy measures HandDrive's tracker and cannot be built without it")
endif()
add_executable(tracker_accuracy TrackerAccuracy.cpp)
target_link_libraries(tracker_accuracy PRIVATE handdrive_tracker handdrive_synth handdrive_synth_tools CLI11::CLI11 handdrive_warnings)

# render_frame_bench (render): headless frame time of the default scene at 1280x720, split into
# simulation, rendering and readback, against an empty-frame baseline measured in the same run.
add_executable(render_frame_bench RenderFrameBench.cpp)
target_link_libraries(render_frame_bench PRIVATE handdrive_render handdrive_sim PkgConfig::EPOXY CLI11::CLI11 handdrive_warnings)
target_compile_definitions(render_frame_bench PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")

# tracker_latency (tracker): the paper's Table 1, beside one full-frame cvtColor of the same frames.
add_executable(tracker_latency TrackerLatency.cpp)
target_link_libraries(tracker_latency PRIVATE handdrive_tracker handdrive_synth handdrive_synth_tools CLI11::CLI11 handdrive_warnings)
# A misspelt --sleeve: its one-line error before any frame is rendered.
add_test(NAME tracker_latency_bad_sleeve COMMAND tracker_latency --sleeve bare)
set_tests_properties(tracker_latency_bad_sleeve PROPERTIES TIMEOUT 30
  PASS_REGULAR_EXPRESSION "^tracker_latency: sleeve 'bare': expected long, elbow, short or none\n$")

# gesture_latency (app, issue 8): capture -> applied controls through the real LivePipeline, a
# 640x480 30 fps synthetic video in real time with the process pinned to one core, beside one
# full-frame cvtColor measured in the same run.
add_executable(gesture_latency GestureLatency.cpp)
target_link_libraries(gesture_latency PRIVATE handdrive_app handdrive_synth handdrive_synth_tools opencv_videoio CLI11::CLI11 handdrive_warnings)
target_compile_definitions(gesture_latency PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")

# soak (issue 11): an hour's autopilot drive, the tracker on a ten-minute video and a ten-minute
# rendered drive, each watched for memory growth and non-numbers. It takes many minutes, so it is
# left out of the default run (tools/test.sh passes -LE soak); run it with `ctest -L soak`.
add_test(NAME soak COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/soak.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/soak)
set_tests_properties(soak PROPERTIES LABELS soak TIMEOUT 5400)

# tracker_sets.sh's bad arguments: a one-line error naming what was expected, exit status 2, and
# no run started.
add_test(NAME tracker_sets_rejects_bad_arguments
         COMMAND sh -c [=[
out=$(TRACKER_SETS_JOBS=0 "$0" tuning "$1" "$2" 2>&1); rc=$?
[ "$rc" -eq 2 ] && [ "$out" = "tracker_sets: TRACKER_SETS_JOBS='0': expected a positive whole number" ] || { echo "jobs 0: rc $rc, '$out'"; exit 1; }
out=$(TRACKER_SETS_JOBS=two "$0" tuning "$1" "$2" 2>&1); rc=$?
[ "$rc" -eq 2 ] && [ "$out" = "tracker_sets: TRACKER_SETS_JOBS='two': expected a positive whole number" ] || { echo "jobs two: rc $rc, '$out'"; exit 1; }
out=$("$0" tunning "$1" "$2" 2>&1); rc=$?
[ "$rc" -eq 2 ] && [ "$out" = "tracker_sets: 'tunning': expected tuning, heldout or all" ] || { echo "kind: rc $rc, '$out'"; exit 1; }
[ -z "$(ls -A "$2")" ] || { echo "a run was started: $(ls "$2")"; exit 1; }
]=] ${CMAKE_CURRENT_SOURCE_DIR}/tracker_sets.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tracker_sets_bad_arguments)
set_tests_properties(tracker_sets_rejects_bad_arguments PROPERTIES TIMEOUT 60)

# osc_bench (net, issue 10): OSC loopback latency (send -> kept, send -> applied in a 240 Hz
# simulation tick; median, p95) and the bundle rate held without loss, on one core.
add_executable(osc_bench OscBench.cpp)
target_link_libraries(osc_bench PRIVATE handdrive_net handdrive_sim CLI11::CLI11 handdrive_warnings)

# tracker_real (issue 9 item 6): HandDrive's tracker and the CamShift baseline on the small real
# test set tests/data/real/ (photographs labelled by eye), one row per item and a summary against
# the goals. handdrive_real_set reads the set's manifest and labels (unit-tested in tests/synth).
add_library(handdrive_real_set RealSet.cpp)
target_include_directories(handdrive_real_set PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handdrive_real_set PUBLIC handdrive_tracker PRIVATE opencv_imgcodecs opencv_videoio handdrive_warnings)
add_executable(tracker_real TrackerReal.cpp)
target_link_libraries(tracker_real PRIVATE handdrive_real_set handdrive_tracker handdrive_synth_tools CLI11::CLI11
  handdrive_warnings)
target_compile_definitions(tracker_real PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Runs on the whole set and checks only that every item and label loads and every item runs: the
# tracker does not meet the real set's goals yet, so no accuracy is asserted (run it by hand for
# the table; --require-goals makes it fail when a goal is missed).
add_test(NAME tracker_real_runs COMMAND tracker_real --set ${CMAKE_SOURCE_DIR}/tests/data/real/items.csv --still-frames 40 --score-frames 10)
set_tests_properties(tracker_real_runs PROPERTIES LABELS real TIMEOUT 300)
# A manifest that cannot be read is one line naming it (exit status 2), not a crash or an empty table.
add_test(NAME tracker_real_bad_set COMMAND tracker_real --set ${CMAKE_BINARY_DIR}/no-such-set.csv)
set_tests_properties(tracker_real_bad_set PROPERTIES LABELS real
  PASS_REGULAR_EXPRESSION "^tracker_real: [^\n]*no-such-set.csv: cannot open for reading\n$")
# The labelling helper (tools/label) draws one item's labels, a grid and a tracker's estimates.
add_test(NAME handdrive_label_draws COMMAND handdrive-label --media ${CMAKE_SOURCE_DIR}/tests/data/real/messi5.jpg
  --labels ${CMAKE_SOURCE_DIR}/tests/data/real/messi5.csv --tracked ${CMAKE_SOURCE_DIR}/tests/data/real/messi5.csv
  --grid 20 --zoom 1.5 --out ${CMAKE_BINARY_DIR}/handdrive_label_check.png)
set_tests_properties(handdrive_label_draws PROPERTIES LABELS real PASS_REGULAR_EXPRESSION "3 labelled part\\(s\\) drawn")
# A picture or a label file that cannot be read is one line naming it (exit status 2).
add_test(NAME handdrive_label_bad_media COMMAND handdrive-label --media ${CMAKE_BINARY_DIR}/no-such-picture.jpg
  --out ${CMAKE_BINARY_DIR}/handdrive_label_bad.png)
set_tests_properties(handdrive_label_bad_media PROPERTIES LABELS real
  PASS_REGULAR_EXPRESSION "handdrive-label: [^\n]*no-such-picture.jpg: no such file \\(expected a picture or a video\\)\n")
# A file that exists but is neither a picture nor a video (a label file given as the media).
add_test(NAME handdrive_label_undecodable_media COMMAND handdrive-label --media ${CMAKE_SOURCE_DIR}/tests/data/real/messi5.csv
  --out ${CMAKE_BINARY_DIR}/handdrive_label_bad.png)
set_tests_properties(handdrive_label_undecodable_media PROPERTIES LABELS real
  PASS_REGULAR_EXPRESSION "handdrive-label: [^\n]*messi5.csv: cannot read as an image or a video\n")
add_test(NAME handdrive_label_bad_labels COMMAND handdrive-label --media ${CMAKE_SOURCE_DIR}/tests/data/real/messi5.jpg
  --labels ${CMAKE_BINARY_DIR}/no-such-labels.csv --out ${CMAKE_BINARY_DIR}/handdrive_label_bad.png)
set_tests_properties(handdrive_label_bad_labels PROPERTIES LABELS real
  PASS_REGULAR_EXPRESSION "handdrive-label: [^\n]*no-such-labels.csv: cannot open for reading\n")
