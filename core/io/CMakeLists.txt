# File formats (docs/formats.md): PLUS sequence metafiles, IGSTK and PLUS calibration XML,
# ITK .tfm/.h5, and uscal's own CSV/JSON interchange files.
target_sources(uscal_core PRIVATE
  text_fields.cpp
  metafile_header.cpp
  pixel_block_stream.cpp
  sequence_frame_fields.cpp
  sequence_header_keys.cpp
  nrrd_sequence_header.cpp
  sequence_metafile_reader.cpp
  sequence_nrrd_writer.cpp
  sequence_metafile_writer.cpp
  sequence_recorder.cpp
  csv_table.cpp
  pose_columns.cpp
  poses_csv.cpp
  tool_poses.cpp
  points_csv.cpp
  lines_csv.cpp
  csv_appender.cpp
  phantom_json.cpp
  xml_text.cpp
  igstk_xml.cpp
  plus_transform.cpp
  plus_calibration_results.cpp
  pivot_tip_json.cpp
  plus_config.cpp
  slicer_scene.cpp
  itk_transform_types.cpp
  itk_tfm.cpp
  itk_h5.cpp
  slicer_transform_file.cpp
  calibration_file.cpp
  value_checks.cpp
  sequence_summary.cpp
  file_description.cpp
)
# ITK's .h5 transform files through HDF5's C API (docs/dependencies.md).
target_include_directories(uscal_core SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(uscal_core PRIVATE ${HDF5_C_DEFINITIONS})
# Only libhdf5 itself: the Debian library brings its own dependencies.
target_link_libraries(uscal_core PRIVATE ${HDF5_C_LIBRARY_hdf5})
