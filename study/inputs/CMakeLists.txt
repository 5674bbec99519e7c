tribo_study_library(inputs
  SOURCES fit_model.cpp fit_study.cpp sensitivity.cpp tornado_figure.cpp
  LIBS tribo_study_job tribo_study_core tribo_plots)
