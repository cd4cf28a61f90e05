# The files a user of the studio's Pivot and Evaluation tabs would have, simulated: for the
# demo and screenshot drivers and the tests, not for the product's code paths.
add_library(uscal_demo_files STATIC demo/studio_demo_files.cpp)
target_link_libraries(uscal_demo_files PUBLIC uscal_core)
uscal_target_warnings(uscal_demo_files)

# Thin mains. The CLI's subcommands live in app/cli/, one file each; they parse flags into
# core options structs and call core components.

# The --version text of both programs (cmake/UscalVersion.cmake writes the header).
add_library(uscal_version STATIC version.cpp)
target_include_directories(uscal_version PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(uscal_version PUBLIC uscal_core)
uscal_target_warnings(uscal_version)

# What the subcommands share and the tests use directly: the progress line, `--out -`,
# --phantom-def names.
add_library(uscal_cli_support STATIC
  cli/progress_line.cpp
  cli/standard_output.cpp
  cli/phantom_definition_flag.cpp)
target_link_libraries(uscal_cli_support PUBLIC uscal_core)
uscal_target_warnings(uscal_cli_support)

add_executable(uscal
  uscal_main.cpp
  cli/exit_codes.cpp
  cli/global_flags.cpp
  cli/calibration_flags.cpp
  cli/bench_command.cpp
  cli/bench_io.cpp
  cli/info_command.cpp
  cli/convert_command.cpp
  cli/bench_simulate.cpp
  cli/simulate_command.cpp
  cli/detect_lines_command.cpp
  cli/bench_detect_lines.cpp
  cli/bench_timing.cpp
  cli/flag_numbers.cpp
  cli/segment_wires_command.cpp
  cli/bench_segment_wires.cpp
  cli/calibrate_command.cpp
  cli/pivot_command.cpp
  cli/register_phantom_command.cpp
  cli/bench_calibrate.cpp
  cli/bench_memory.cpp
  cli/bench_live.cpp
  cli/bench_coverage.cpp
  cli/bench_needs.cpp
  cli/bench_motion_range.cpp
  cli/evaluate_command.cpp
  cli/reproduce_command.cpp
  cli/record_command.cpp
  cli/record_live.cpp
  cli/confirm_keys.cpp
  cli/roi_flags.cpp
  cli/temporal_calibrate_command.cpp
  cli/diagrams_command.cpp
  cli/serve_calibration_command.cpp
)
target_link_libraries(uscal PRIVATE uscal_cli_support uscal_core uscal_devices uscal_version
  CLI11::CLI11)
uscal_target_warnings(uscal)
install(TARGETS uscal RUNTIME DESTINATION bin)  # bin/ and share/uscal: resource_paths.h

if(USCAL_BUILD_GUI)
  # The screenshot and demo drivers (--screenshot): scaffolding, kept out of the product's
  # ui library (issue 16); they drive the window through its public requests and signals.
  set(CMAKE_AUTOMOC ON)
  add_library(uscal_studio_demo STATIC
    studio_demo/annotation_demo.cpp
    studio_demo/demo_workflow.cpp
    studio_demo/live_bench.cpp
    studio_demo/plus_demo.cpp
  )
  target_link_libraries(uscal_studio_demo PUBLIC uscal_ui)
  uscal_target_warnings(uscal_studio_demo)
  add_executable(uscal-studio studio_main.cpp)
  target_link_libraries(uscal-studio PRIVATE uscal_ui uscal_studio_demo uscal_version)
  uscal_target_warnings(uscal-studio)
  install(TARGETS uscal-studio RUNTIME DESTINATION bin)
endif()
