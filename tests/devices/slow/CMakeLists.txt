# Device tests that take seconds each: the latency recovery on simulated scans, the
# OpenIGTLink client against pyigtl (from the build tree's venv; skipped with a message when
# it is missing), and the `uscal record` / `uscal temporal-calibrate` binary end to end.
uscal_add_gtest(devices_slow_tests LABELS slow SOURCES
  ../igtl_test_server.cpp
  pyigtl_peer.cpp
  pyigtl_client_test.cpp
  record_cli_test.cpp
  record_hostile_peer_test.cpp
  serve_calibration_test.cpp
  temporal_calibration_test.cpp
  LIBS uscal_devices uscal_openigtlink)
add_dependencies(devices_slow_tests uscal)

# `uscal record --live-calibrate` end to end, in real time: about a minute.
uscal_add_gtest(live_calibration_cli_tests LABELS slow SOURCES live_calibration_cli_test.cpp
  advice_following_cli_test.cpp
  LIBS uscal_core)
add_dependencies(live_calibration_cli_tests uscal)

# `uscal record --live-calibrate cross-wire|wire` end to end, in real time: about 40 s.
uscal_add_gtest(live_wire_calibration_cli_tests LABELS slow SOURCES
  live_wire_calibration_cli_test.cpp LIBS uscal_core)
add_dependencies(live_wire_calibration_cli_tests uscal)
