# Tests of the device layer. Everything network-related stays on 127.0.0.1 with bounded
# waits; no hardware is needed (the pedal test only enumerates).
uscal_add_gtest(devices_tests LABELS unit SOURCES
  device_test_sink.h
  igtl_test_server.cpp
  pose_history_test.cpp
  acquisition_machine_test.cpp
  acquisition_component_test.cpp
  sequence_playback_test.cpp
  opencv_frame_grabber_test.cpp
  igtl_messages_test.cpp
  igtl_framer_test.cpp
  igtl_client_test.cpp
  pedal_report_test.cpp
  hid_foot_pedal_test.cpp
  LIBS uscal_devices uscal_openigtlink)
add_subdirectory(slow)
