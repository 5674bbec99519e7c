tribo_study_library(design
  SOURCES separation.cpp design_point.cpp design_runs.cpp
  LIBS tribo_study_job tribo_study_core tribo_separator tribo_reduced)
