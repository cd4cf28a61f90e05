target_sources(uscal_core PRIVATE errors.cpp atomic_file.cpp input_file.cpp log.cpp printable.cpp)
