tribo_study_library(report
  SOURCES paper_report.cpp paper_figures.cpp report_figure.cpp paper_verification.cpp dem_comparison.cpp
    paper_unpublished.cpp paper_alternatives.cpp paper_crosscheck.cpp paper_design.cpp
  LIBS tribo_study_campaigns tribo_study_verification tribo_study_calibration tribo_study_core tribo_plots)
