# uscal_devices: acquisition (video sources, trackers, triggers, the acquisition component).
# Depends on core; no widgets (docs/devices.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
# Debian's libopenigtlink-dev ships a plain config file (include and library directories, no
# imported target): wrap it in one.
find_package(OpenIGTLink REQUIRED NO_MODULE)
find_library(USCAL_OPENIGTLINK_LIBRARY NAMES ${OpenIGTLink_LIBRARIES}
             HINTS ${OpenIGTLink_LIBRARY_DIRS} REQUIRED)
add_library(uscal_openigtlink INTERFACE)
target_include_directories(uscal_openigtlink SYSTEM INTERFACE ${OpenIGTLink_INCLUDE_DIRS})
target_link_libraries(uscal_openigtlink INTERFACE ${USCAL_OPENIGTLINK_LIBRARY})

add_library(uscal_devices STATIC
  device.cpp
  device_clock.cpp
  device_thread.cpp
  pose_history.cpp
  acquisition_options.cpp
  acquisition_machine.cpp
  acquisition_stats.cpp
  acquisition_component.cpp
  sequence_playback.cpp
  simulated_ultrasound.cpp
  opencv_frame_grabber.cpp
  tcp_connection.cpp
  igtl_messages.cpp
  igtl_framer.cpp
  igtl_client.cpp
  igtl_transform_server.cpp
  pedal_report.cpp
  hid_foot_pedal.cpp
  manual_trigger.cpp
  device_set.cpp
  temporal_calibration.cpp
)
target_link_libraries(uscal_devices
  PUBLIC uscal_core
  PRIVATE uscal_openigtlink PkgConfig::HIDAPI)
uscal_target_warnings(uscal_devices)
