# Tests of plots/: one executable, one ctest entry per Boost.Test suite (test_plots.SUITE).
tribo_test_executable(test_plots
  SOURCES test_figure.cpp test_figure_errors.cpp test_validators.cpp
  LIBS tribo_plots
  SUITES figure_files log_axes output_folder series_checks gnuplot_failures validators)
