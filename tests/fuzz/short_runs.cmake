# Short fuzz runs in the normal build (docs/fuzzing.md): each libFuzzer target's
# LLVMFuzzerTestOneInput linked with short_run_driver.cpp instead of libFuzzer, run for a few
# seconds from the seed corpus (label `slow`), so that a regression of any parser shows in CI.
set(USCAL_FUZZ_SHORT_SECONDS 5 CACHE STRING "seconds of each short fuzz run")
set(USCAL_FUZZ_SHORT_CORPUS ${PROJECT_BINARY_DIR}/fuzz-short-corpus)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME fuzz_short_seed_corpus COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_LIST_DIR}/make_seed_corpus.py ${USCAL_FUZZ_SHORT_CORPUS})
set_tests_properties(fuzz_short_seed_corpus PROPERTIES
  FIXTURES_SETUP uscal_fuzz_corpus LABELS slow)
add_library(uscal_fuzz_short_driver OBJECT ${CMAKE_CURRENT_LIST_DIR}/short_run_driver.cpp)
uscal_target_warnings(uscal_fuzz_short_driver)
foreach(parser ${USCAL_FUZZ_PARSERS})
  add_executable(fuzz_short_${parser} ${CMAKE_CURRENT_LIST_DIR}/fuzz_${parser}.cpp
    $<TARGET_OBJECTS:uscal_fuzz_short_driver>)
  target_link_libraries(fuzz_short_${parser} PRIVATE uscal_core)
  target_include_directories(fuzz_short_${parser} PRIVATE ${PROJECT_SOURCE_DIR})
  uscal_target_warnings(fuzz_short_${parser})
  add_test(NAME fuzz_short_${parser}
    COMMAND fuzz_short_${parser} ${USCAL_FUZZ_SHORT_SECONDS} 1 ${USCAL_FUZZ_SHORT_CORPUS}/${parser})
  set_tests_properties(fuzz_short_${parser} PROPERTIES FIXTURES_REQUIRED uscal_fuzz_corpus
    LABELS slow TIMEOUT 120)
endforeach()
