tribo_study_library(verification
  SOURCES collision_setup.cpp verify_tables.cpp verify_runs.cpp
  LIBS tribo_study_core tribo_verify)
