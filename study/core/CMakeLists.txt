tribo_study_library(core
  SOURCES context.cpp samples.cpp dem_case_match.cpp paper_agreement.cpp parallel.cpp run_limits.cpp
  LIBS Threads::Threads tribo_io tribo_input tribo_numerics fmt::fmt)
target_compile_definitions(tribo_study_core PUBLIC TRIBO_VERSION="${PROJECT_VERSION}")
