# tribo_run: cases turned into DEM runs of the charger (setup, insertion, exit; dt given by the caller).
add_library(tribo_run
  charger_setup.cpp
  charger_run.cpp
  insertion.cpp
  overlap_check.cpp
)
target_include_directories(tribo_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_run PUBLIC tribo_dem tribo_input GSL::gsl fmt::fmt)
