# Precision and accuracy measures of the papers (docs/references.md), the validation on
# independent sets, and the printable report.
target_sources(uscal_core PRIVATE
  sample_statistics.cpp
  streaming_summary.cpp
  normality_test.cpp
  reconstruct_point.cpp
  point_cloud_statistics.cpp
  calibration_precision.cpp
  reconstruction_precision.cpp
  reconstruction_accuracy.cpp
  distances_csv.cpp
  calibration_difference.cpp
  validation.cpp
  n_wire_validation.cpp
  n_wire_model_selection.cpp
  n_wire_workflow.cpp
  calibration_residual_map.cpp
  evaluation_tables.cpp
  html_text.cpp
  svg_plot.cpp
  evaluation_sections.cpp
  html_report.cpp
  references.cpp
  localised_features.cpp
  point_views.cpp
  prager_reproduction.cpp
  prager_reproduction_text.cpp
  evaluated_calibration.cpp
  evaluation_run.cpp
  evaluation_histograms.cpp)
