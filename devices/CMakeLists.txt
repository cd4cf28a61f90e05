# uscal_devices: acquisition (video sources, trackers, triggers). Depends on core; no widgets.
add_library(uscal_devices INTERFACE)
target_link_libraries(uscal_devices INTERFACE uscal_core)
