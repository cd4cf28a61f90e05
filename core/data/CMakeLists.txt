target_sources(uscal_core PRIVATE gray_image.cpp tracked_frame.cpp phantom.cpp
  phantom_definition.cpp)
