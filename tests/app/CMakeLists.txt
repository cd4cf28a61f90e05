# The programs themselves (app/): their flags and conventions, the progress line on a
# terminal, the installed tree. The tests run the built binaries.
uscal_add_gtest(app_tests LABELS unit SOURCES
  app_test_support.cpp
  progress_line_test.cpp
  progress_terminal_test.cpp
  uscal_program_test.cpp
  install_test.cpp
  LIBS uscal_cli_support util)
target_compile_definitions(app_tests PRIVATE
  USCAL_PROJECT_VERSION="${PROJECT_VERSION}"
  USCAL_CMAKE_COMMAND="${CMAKE_COMMAND}")
add_dependencies(app_tests uscal)
if(USCAL_BUILD_GUI)
  add_dependencies(app_tests uscal-studio)
endif()

add_test(NAME UscalVersionWithoutGit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${PROJECT_BINARY_DIR}/test-output/version-without-git
          -P ${CMAKE_CURRENT_SOURCE_DIR}/version_without_git.cmake)
set_tests_properties(UscalVersionWithoutGit PROPERTIES LABELS unit)
