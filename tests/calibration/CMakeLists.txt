# Tests of study/calibration: `dmls-study calibrate` through the executable.
target_sources(dmls_tests PRIVATE
  test_calibration.cpp
)
