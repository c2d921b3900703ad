# Tests of study/campaign, through the executable.
target_sources(dmls_tests PRIVATE
  test_campaign.cpp
)
