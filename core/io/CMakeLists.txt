# File formats (docs/formats.md): PLUS sequence metafiles, IGSTK and PLUS calibration XML, ITK .tfm,
# and uscal's own CSV/JSON interchange files.
target_sources(uscal_core PRIVATE
  text_fields.cpp
  metafile_header.cpp
  pixel_block_stream.cpp
  sequence_frame_fields.cpp
  sequence_header_keys.cpp
  sequence_metafile_reader.cpp
  sequence_metafile_writer.cpp
  sequence_recorder.cpp
  csv_table.cpp
  pose_columns.cpp
  poses_csv.cpp
  tool_poses.cpp
  points_csv.cpp
  lines_csv.cpp
  phantom_json.cpp
  xml_text.cpp
  igstk_xml.cpp
  plus_transform.cpp
  plus_calibration_results.cpp
  pivot_tip_json.cpp
  plus_config.cpp
  itk_tfm.cpp
  calibration_file.cpp
  value_checks.cpp
  sequence_summary.cpp
  file_description.cpp
)
