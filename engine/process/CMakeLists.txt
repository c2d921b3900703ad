# process: the stages of the DMLS cycle (deposit, recoat, laser, hold) on one bed.
target_sources(dmls_engine PRIVATE
  bed_walls.cpp
  mechanical_stages.cpp
  process_run.cpp
  process_spec.cpp
  thermal_stages.cpp
)
