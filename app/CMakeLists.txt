# Thin mains. The CLI's subcommands live in app/cli/, one file each; they parse flags into
# core options structs and call core components.
add_executable(uscal
  uscal_main.cpp
  cli/exit_codes.cpp
  cli/bench_command.cpp
)
target_link_libraries(uscal PRIVATE uscal_core uscal_devices CLI11::CLI11)
uscal_target_warnings(uscal)

if(USCAL_BUILD_GUI)
  add_executable(uscal-studio studio_main.cpp)
  target_link_libraries(uscal-studio PRIVATE uscal_ui)
  uscal_target_warnings(uscal-studio)
endif()
