uscal_add_gtest(core_util_tests LABELS unit SOURCES
  atomic_file_test.cpp
  user_text_test.cpp
  input_file_test.cpp
  printable_test.cpp)
