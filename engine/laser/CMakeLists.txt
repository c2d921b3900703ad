# laser: scan paths and laser heat sources; sources are added to dmls_engine here.
target_sources(dmls_engine PRIVATE
  rosenthal.cpp
  surface_depth.cpp
  scan_path.cpp
  surface_beam.cpp
  top_view.cpp
)
target_link_libraries(dmls_engine PRIVATE fmt::fmt)
