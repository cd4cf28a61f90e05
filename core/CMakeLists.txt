# uscal_core: Qt-free. Each subfolder adds its sources with target_sources().
add_library(uscal_core STATIC)
target_include_directories(uscal_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uscal_core
  PUBLIC Eigen3::Eigen Ceres::ceres ${OpenCV_LIBS} nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE ZLIB::ZLIB pugixml::pugixml)
target_include_directories(uscal_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
uscal_target_warnings(uscal_core)

add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(data)
add_subdirectory(io)
add_subdirectory(simulation)
add_subdirectory(robust)
add_subdirectory(calibration)
add_subdirectory(segmentation)
add_subdirectory(evaluation)
add_subdirectory(statemachine)
add_subdirectory(session)
