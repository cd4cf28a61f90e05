# libFuzzer targets, one per parser (issue 2, "Reliability"). Only with -DUSCAL_FUZZ=ON and
# clang (CC=clang CXX=clang++); see docs/fuzzing.md for the commands and the figures.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "USCAL_FUZZ needs clang (CC=clang CXX=clang++): libFuzzer is part of clang")
endif()

# The parsers and what they stand on (core/io, util, data, geometry), built once more with
# coverage instrumentation and AddressSanitizer. Not all of uscal_core: Ceres-heavy code takes
# many minutes under ASan and no parser reaches it.
file(GLOB USCAL_FUZZ_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/core/io/*.cpp
  ${PROJECT_SOURCE_DIR}/core/util/*.cpp
  ${PROJECT_SOURCE_DIR}/core/data/*.cpp
  ${PROJECT_SOURCE_DIR}/core/geometry/*.cpp
  ${PROJECT_SOURCE_DIR}/core/evaluation/distances_csv.cpp)
add_library(uscal_fuzz_parsers STATIC ${USCAL_FUZZ_SOURCES})
target_include_directories(uscal_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(uscal_fuzz_parsers SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(uscal_fuzz_parsers PUBLIC Eigen3::Eigen opencv_core nlohmann_json::nlohmann_json
  Threads::Threads ZLIB::ZLIB pugixml::pugixml ${HDF5_C_LIBRARY_hdf5})
target_include_directories(uscal_fuzz_parsers SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_options(uscal_fuzz_parsers PRIVATE -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer -g)
target_link_options(uscal_fuzz_parsers INTERFACE -fsanitize=address)
uscal_target_warnings(uscal_fuzz_parsers)

include(${CMAKE_CURRENT_LIST_DIR}/parsers.cmake)
foreach(parser ${USCAL_FUZZ_PARSERS})
  add_executable(fuzz_${parser} fuzz_${parser}.cpp)
  target_compile_options(fuzz_${parser} PRIVATE -fsanitize=fuzzer,address -g)
  target_link_options(fuzz_${parser} PRIVATE -fsanitize=fuzzer,address)
  target_link_libraries(fuzz_${parser} PRIVATE uscal_fuzz_parsers)
  uscal_target_warnings(fuzz_${parser})
endforeach()

# The OpenIGTLink stream (devices/igtl_framer.cpp, devices/igtl_messages.cpp) and the two
# core files they stand on, instrumented the same way; libopenigtlink and OpenCV as they are.
add_executable(fuzz_igtl_stream fuzz_igtl_stream.cpp
  ${PROJECT_SOURCE_DIR}/devices/igtl_framer.cpp
  ${PROJECT_SOURCE_DIR}/devices/igtl_messages.cpp
  ${PROJECT_SOURCE_DIR}/core/util/printable.cpp
  ${PROJECT_SOURCE_DIR}/core/data/gray_image.cpp)
target_include_directories(fuzz_igtl_stream PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(fuzz_igtl_stream SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(fuzz_igtl_stream PRIVATE
  -fsanitize=fuzzer,address -fno-omit-frame-pointer -g)
target_link_options(fuzz_igtl_stream PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_igtl_stream PRIVATE
  uscal_openigtlink Eigen3::Eigen opencv_core opencv_imgproc)
uscal_target_warnings(fuzz_igtl_stream)
