# ctest: cmake/UscalVersion.cmake where no git checkout holds the sources (a tarball: in a
# folder outside any repository, and inside some other repository) gives the project
# version alone. Run with -DSOURCE_DIR=... -DWORK_DIR=...
foreach(place outside inside)
  if(place STREQUAL outside)
    string(RANDOM LENGTH 8 suffix)
    set(work "/tmp/uscal-version-test-${suffix}")
  else()
    set(work "${WORK_DIR}")
  endif()
  file(REMOVE_RECURSE "${work}")
  file(COPY "${SOURCE_DIR}/cmake/UscalVersion.cmake" "${SOURCE_DIR}/cmake/uscal_version.h.in"
       DESTINATION "${work}/src/cmake")
  set(PROJECT_SOURCE_DIR "${work}/src")
  set(PROJECT_BINARY_DIR "${work}/build")
  set(PROJECT_VERSION 9.8.7)
  include("${work}/src/cmake/UscalVersion.cmake")
  file(READ "${work}/build/generated/app/uscal_version.h" header)
  file(REMOVE_RECURSE "${work}")
  if(NOT header MATCHES "#define USCAL_VERSION_TEXT \"9.8.7\"\n")
    message(FATAL_ERROR
      "sources ${place} a repository: expected version 9.8.7 alone, got:\n${header}")
  endif()
endforeach()
message(STATUS "version without git: 9.8.7 in both places")
