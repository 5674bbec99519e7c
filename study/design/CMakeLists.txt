tribo_study_library(design
  SOURCES separation.cpp
  LIBS tribo_study_core tribo_separator tribo_reduced)
