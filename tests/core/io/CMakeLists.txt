# VTK's MetaImage reader is the independent check of the metafiles we write (tests only; VTK's
# CMake package needs the C language, which the top-level project enables).
find_package(VTK REQUIRED COMPONENTS IOImage CommonCore)

uscal_add_gtest(core_io_tests LABELS unit SOURCES
  io_test_support.cpp
  sequence_metafile_test.cpp
  sequence_metafile_bad_input_test.cpp
  sequence_recorder_test.cpp
  vtk_metaimage_check_test.cpp
  points_csv_test.cpp
  poses_csv_test.cpp
  tool_poses_test.cpp
  lines_csv_test.cpp
  phantom_json_test.cpp
  igstk_xml_test.cpp
  plus_transform_test.cpp
  plus_calibration_results_test.cpp
  plus_config_test.cpp
  itk_tfm_test.cpp
  slicer_simpleitk_test.cpp
  nrrd_sequence_test.cpp
  uscal_cli_test.cpp
  uscal_cli_slicer_test.cpp
  regression_inputs_test.cpp
  LIBS VTK::IOImage VTK::CommonCore uscal_demo_files)
# uscal_cli_test.cpp runs the built CLI.
add_dependencies(core_io_tests uscal)
