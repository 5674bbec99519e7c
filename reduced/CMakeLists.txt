# tribo_reduced: the fast surrogate (population balance, moment equations, linear predictor).
add_library(tribo_reduced
  moments.cpp
  monte_carlo.cpp
  predictor.cpp
  distribution.cpp
  population_events.cpp
  population.cpp
  sample_prediction.cpp
  parameter_sampling.cpp
  feed_rate.cpp
  exchange_moments.cpp
  dem_files.cpp
  dem_statistics.cpp
)
target_include_directories(tribo_reduced PUBLIC ${PROJECT_SOURCE_DIR})
# numerics: CVODE for the moment equations; charging: the DEM's own transfer kernel (Eqs. 12-18),
# one implementation for both; cases: the strict CSV reader of the DEM result files.
target_link_libraries(tribo_reduced PUBLIC tribo_numerics tribo_charging tribo_input GSL::gsl)
