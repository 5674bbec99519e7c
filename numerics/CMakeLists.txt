# tribo_numerics: numerical tools with no physics in them: the CVODE wrapper (SUNDIALS), sample
# statistics (GSL's t distribution), the sensitivity and fit numerics (Morris screening, a Sobol'
# design, weighted nonlinear least squares and a quadratic response surface on GSL, a resumable
# cache of model evaluations) and, header-only, the SIMD lane types and the input ranges.
add_library(tribo_numerics
  cvode_solver.cpp
  statistics.cpp
  evaluation_cache.cpp
  morris.cpp
  sobol_design.cpp
  least_squares.cpp
)
target_include_directories(tribo_numerics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_numerics PUBLIC
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense GSL::gsl)

add_subdirectory(surface)
