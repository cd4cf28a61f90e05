find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (tolerance comparisons, the path of ../shared/data).
add_library(uscal_test_support STATIC test_support.cpp)
target_link_libraries(uscal_test_support PUBLIC uscal_core GTest::gtest)
target_include_directories(uscal_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(uscal_test_support PUBLIC
  USCAL_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  USCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  USCAL_BINARY_DIR="${PROJECT_BINARY_DIR}")

# uscal_add_gtest(NAME LABELS <unit|slow|gui ...> SOURCES ... [LIBS ...])
# One executable per tests/ subfolder keeps link time low; ctest sees each TEST separately.
# RESOURCE_LOCK: tests holding the same lock never run at once under ctest -j (the GUI tests
# share one X display, and those that click with xdotool would click into each other's windows).
function(uscal_add_gtest name)
  cmake_parse_arguments(ARG "" "RESOURCE_LOCK" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE uscal_test_support GTest::gtest_main ${ARG_LIBS})
  uscal_target_warnings(${name})
  set(properties LABELS "${ARG_LABELS}")
  if(ARG_RESOURCE_LOCK)
    list(APPEND properties RESOURCE_LOCK "${ARG_RESOURCE_LOCK}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES ${properties})
endfunction()

add_subdirectory(core)
add_subdirectory(devices)

# Hostile inputs against the real executable (tests/hostile/hostile_inputs.py): every reader
# refuses what it cannot handle in under 2 s, with exit code 2 and one line.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME hostile_inputs
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/hostile_inputs.py $<TARGET_FILE:uscal>)
set_tests_properties(hostile_inputs PROPERTIES LABELS unit TIMEOUT 600)

include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/parsers.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/short_runs.cmake)

add_subdirectory(app)
if(USCAL_BUILD_GUI)
  add_subdirectory(ui)
endif()
