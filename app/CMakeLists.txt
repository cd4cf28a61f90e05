# Thin mains. The CLI's subcommands live in app/cli/, one file each; they parse flags into
# core options structs and call core components.
add_executable(uscal
  uscal_main.cpp
  cli/exit_codes.cpp
  cli/calibration_flags.cpp
  cli/bench_command.cpp
  cli/bench_io.cpp
  cli/info_command.cpp
  cli/convert_command.cpp
  cli/bench_simulate.cpp
  cli/simulate_command.cpp
  cli/detect_lines_command.cpp
  cli/bench_detect_lines.cpp
  cli/calibrate_command.cpp
  cli/pivot_command.cpp
  cli/bench_calibrate.cpp
  cli/evaluate_command.cpp
  cli/reproduce_command.cpp
  cli/record_command.cpp
  cli/temporal_calibrate_command.cpp
  cli/diagrams_command.cpp
)
target_link_libraries(uscal PRIVATE uscal_core uscal_devices CLI11::CLI11)
uscal_target_warnings(uscal)

if(USCAL_BUILD_GUI)
  add_executable(uscal-studio studio_main.cpp)
  target_link_libraries(uscal-studio PRIVATE uscal_ui)
  uscal_target_warnings(uscal-studio)
endif()
