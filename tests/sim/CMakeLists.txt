add_executable(sim_tests
  ControlsTest.cpp
  PhysicsSanityTest.cpp
  DeterminismTest.cpp
  AutopilotTest.cpp
  DriveScriptTest.cpp
  TrackTest.cpp
  UnitTests.cpp
  SimulationTest.cpp
  CarSettingsFileTest.cpp
  PeerCarTest.cpp
)
target_link_libraries(sim_tests PRIVATE handdrive_sim GTest::gtest_main handdrive_warnings)
target_compile_definitions(sim_tests PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")
gtest_discover_tests(sim_tests)

# End to end: the headless drive command.
add_test(NAME drive_cli_script
  COMMAND handdrive drive --headless --script ${CMAKE_CURRENT_SOURCE_DIR}/data/lap_mix.json
          --telemetry ${CMAKE_CURRENT_BINARY_DIR}/lap_mix.csv --telemetry-interval 0.5)
set_tests_properties(drive_cli_script PROPERTIES PASS_REGULAR_EXPRESSION "29.00 s simulated")
add_test(NAME drive_cli_autopilot_lap
  COMMAND handdrive drive --headless --autopilot --laps 1 --telemetry ${CMAKE_CURRENT_BINARY_DIR}/autopilot.csv)
set_tests_properties(drive_cli_autopilot_lap PROPERTIES PASS_REGULAR_EXPRESSION "lap 1: [0-9]+\\.[0-9]+ s")
add_test(NAME drive_cli_bad_script
  COMMAND handdrive drive --headless --script ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_range.json)
set_tests_properties(drive_cli_bad_script PROPERTIES WILL_FAIL ON)
add_test(NAME drive_cli_bad_script_message
  COMMAND handdrive drive --headless --script ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_range.json)
set_tests_properties(drive_cli_bad_script_message PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_range.json: entry 1: field 'steer': expected -1..1")
add_test(NAME drive_cli_missing_track
  COMMAND handdrive drive --headless --autopilot --track no_such_track)
set_tests_properties(drive_cli_missing_track PROPERTIES PASS_REGULAR_EXPRESSION "no_such_track.json: cannot open the track file")

# Run after run: two separate processes drive the same script and write byte-identical telemetry.
foreach(run a b)
  add_test(NAME drive_cli_flat_${run}
    COMMAND handdrive drive --headless --track flat --script ${CMAKE_SOURCE_DIR}/assets/scripts/flat_figures.json
            --telemetry ${CMAKE_CURRENT_BINARY_DIR}/flat_figures_${run}.csv)
  set_tests_properties(drive_cli_flat_${run} PROPERTIES FIXTURES_SETUP flat_runs PASS_REGULAR_EXPRESSION "80.00 s simulated")
endforeach()
add_test(NAME drive_cli_flat_identical
  COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/flat_figures_a.csv
          ${CMAKE_CURRENT_BINARY_DIR}/flat_figures_b.csv)
set_tests_properties(drive_cli_flat_identical PROPERTIES FIXTURES_REQUIRED flat_runs)

# Full precision across processes: sim_drive_trace writes every tick's whole state (StateTrace.h, hexfloats)
# for a scripted drive and an autopilot drive; each runs twice and the two traces must be byte-identical.
add_executable(sim_drive_trace DriveTrace.cpp)
target_link_libraries(sim_drive_trace PRIVATE handdrive_sim CLI11::CLI11 handdrive_warnings)
target_include_directories(sim_drive_trace PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(sim_drive_trace PRIVATE HANDDRIVE_DATA_DIR="${HANDDRIVE_DATA_DIR}")
foreach(drive script autopilot)
  if(drive STREQUAL "script")
    set(how --script ${CMAKE_CURRENT_SOURCE_DIR}/data/lap_mix.json --duration 33)
  else()
    set(how --autopilot --duration 30)
  endif()
  foreach(run a b)
    add_test(NAME sim_trace_${drive}_${run}
      COMMAND sim_drive_trace ${how} --out ${CMAKE_CURRENT_BINARY_DIR}/trace_${drive}_${run}.txt)
    set_tests_properties(sim_trace_${drive}_${run} PROPERTIES FIXTURES_SETUP trace_${drive})
  endforeach()
  add_test(NAME sim_trace_${drive}_identical
    COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/trace_${drive}_a.txt
            ${CMAKE_CURRENT_BINARY_DIR}/trace_${drive}_b.txt)
  set_tests_properties(sim_trace_${drive}_identical PROPERTIES FIXTURES_REQUIRED trace_${drive})
endforeach()
