# tribo_plots: figures (CSV + gnuplot script + PNG + SVG, written together) and their checks.
add_library(tribo_plots
  figure.cpp
  check_figure.cpp
  series_rows.cpp
  csv_text.cpp
  script_text.cpp
  log_range.cpp
  run_gnuplot.cpp
  staged_files.cpp
  text.cpp
  png_check.cpp
  svg_check.cpp
  data_read.cpp
)
target_include_directories(tribo_plots PUBLIC ${PROJECT_SOURCE_DIR})
# gnuplot-iostream (header only) needs Boost.Iostreams; Boost.Filesystem for its temp-file helpers.
target_link_libraries(tribo_plots PRIVATE Boost::iostreams Boost::filesystem fmt::fmt)
