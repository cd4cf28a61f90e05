# The version both programs print with --version: the project version and, built from a git
# checkout, `git describe` of the commit configured. A tarball without .git (or a copy inside
# some other repository) prints the project version alone. Evaluated when CMake configures;
# a new commit (a change of HEAD or of its log) makes the next build re-configure.
find_package(Git QUIET)
set(USCAL_GIT_DESCRIPTION "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --show-toplevel --absolute-git-dir
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE git_dirs OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE git_result ERROR_QUIET)
  if(git_result EQUAL 0)
    string(REPLACE "\n" ";" git_dirs "${git_dirs}")
    list(GET git_dirs 0 git_top)
    list(GET git_dirs 1 git_dir)
    file(REAL_PATH "${git_top}" git_top)
    file(REAL_PATH "${PROJECT_SOURCE_DIR}" source_top)
    if(git_top STREQUAL source_top)
      execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
        OUTPUT_VARIABLE USCAL_GIT_DESCRIPTION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      foreach(watched HEAD logs/HEAD)
        if(EXISTS "${git_dir}/${watched}")
          set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${git_dir}/${watched}")
        endif()
      endforeach()
    endif()
  endif()
endif()
set(USCAL_VERSION_TEXT "${PROJECT_VERSION}")
if(USCAL_GIT_DESCRIPTION)
  string(APPEND USCAL_VERSION_TEXT " (git ${USCAL_GIT_DESCRIPTION})")
endif()
message(STATUS "uscal version: ${USCAL_VERSION_TEXT}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/uscal_version.h.in
  ${PROJECT_BINARY_DIR}/generated/app/uscal_version.h @ONLY)
