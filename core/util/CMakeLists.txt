target_sources(uscal_core PRIVATE errors.cpp atomic_file.cpp input_file.cpp log.cpp printable.cpp
  resource_paths.cpp)
# The resources of a build tree are the source tree's (installed binaries use share/uscal).
set_source_files_properties(resource_paths.cpp TARGET_DIRECTORY uscal_core PROPERTIES
  COMPILE_DEFINITIONS USCAL_SOURCE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
