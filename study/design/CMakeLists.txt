tribo_study_library(design
  SOURCES separation.cpp design_point.cpp design_runs.cpp design_outcomes.cpp design_analysis.cpp design_optimum.cpp
    design_tables.cpp design_study.cpp
  LIBS tribo_study_job tribo_study_core tribo_separator tribo_reduced tribo_surface)
