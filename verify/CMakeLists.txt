# tribo_verify: single-contact collisions integrated by CVODE, the same collisions stepped by the
# DEM's velocity Verlet, the convergence study and the single-contact apparatus.
add_library(tribo_verify
  cvode_solver.cpp
  normal_impact.cpp
  oblique_model.cpp
  oblique_impact.cpp
  verlet_collision.cpp
  convergence.cpp
  apparatus.cpp
  validity.cpp
  golden.cpp
)
target_include_directories(tribo_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_verify PUBLIC tribo_dem tribo_cases
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense GSL::gsl)
