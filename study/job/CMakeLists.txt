tribo_study_library(job
  SOURCES dem_job.cpp dem_job_liggghts.cpp dem_restart.cpp input_runs.cpp run_outcomes.cpp
  LIBS tribo_study_calibration tribo_study_core tribo_run tribo_records tribo_charging tribo_liggghts_deck tribo_reduced)
if(TRIBO_HAVE_LIGGGHTS)
  target_link_libraries(tribo_study_job PUBLIC tribo_liggghts)
  target_compile_definitions(tribo_study_job PRIVATE TRIBO_HAVE_LIGGGHTS)
endif()
