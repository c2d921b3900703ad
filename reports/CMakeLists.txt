# What the user looks at: plots, the HTML report, ParaView files and the tables in display units.
# Reads results (CSV, JSON, HDF5, the campaign file); never runs simulations, never links the
# engine, the study layer or the optimizer: of ours only csv/ (dmls_csv, the CSV writer and reader
# it shares with the campaign store). gnuplot is found and run at run time.
add_library(dmls_reports STATIC
  base64.cpp
  analysis_files.cpp
  answer.cpp
  campaign_comparison.cpp
  calibration_report.cpp
  campaign_files.cpp
  campaign_plots.cpp
  campaign_report.cpp
  compare_report.cpp
  comparison.cpp
  display_tables.cpp
  display_units.cpp
  gnuplot.cpp
  hdf5_file.cpp
  html_page.cpp
  input_differences.cpp
  paraview_export.cpp
  plot.cpp
  plot_section.cpp
  report.cpp
  sha256.cpp
  shared_points.cpp
  simulation_comparison.cpp
  simulation_files.cpp
  simulation_plots.cpp
  simulation_report.cpp
  snapshot_reader.cpp
  text_table.cpp
  vtk_polydata.cpp
  zero_contour.cpp
)
dmls_public_headers(dmls_reports ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dmls_reports
  PUBLIC dmls_csv fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE dmls_warnings hdf5::hdf5 tomlplusplus::tomlplusplus)
