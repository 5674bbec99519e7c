# tribo_records: observers of the DEM loop and what they write (events, snapshots, statistics).
add_library(tribo_records
  vtu_writer.cpp
  event_log.cpp
  run_summary.cpp
  contact_stats.cpp
)
target_include_directories(tribo_records PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_records PUBLIC tribo_numerics tribo_io tribo_dem tribo_run GSL::gsl fmt::fmt)
