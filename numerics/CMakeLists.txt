# tribo_numerics: numerical tools with no physics in them: the CVODE wrapper (SUNDIALS), sample
# statistics (GSL's t distribution) and, header-only, the SIMD lane types.
add_library(tribo_numerics
  cvode_solver.cpp
  statistics.cpp
)
target_include_directories(tribo_numerics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_numerics PUBLIC
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense GSL::gsl)
