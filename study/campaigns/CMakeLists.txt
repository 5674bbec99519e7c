tribo_study_library(campaigns
  SOURCES dem_all.cpp sweep.cpp bare_tube.cpp dem_results.cpp crosscheck.cpp crosscheck_table.cpp
    reduced_all.cpp feed_study.cpp ci_widened_range.cpp
  LIBS tribo_study_job tribo_study_calibration tribo_study_core tribo_reduced)
if(TRIBO_HAVE_LIGGGHTS)
  target_compile_definitions(tribo_study_campaigns PRIVATE TRIBO_HAVE_LIGGGHTS)
endif()
