# One test executable per core/ subfolder, each declared in its own CMakeLists.txt.
foreach(sub util geometry data io simulation robust calibration segmentation evaluation statemachine session)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
