# tribo_verify: single-contact collisions integrated by CVODE, the same collisions stepped by the
# DEM's velocity Verlet, the convergence study and the single-contact apparatus.
add_library(tribo_verify
  normal_impact.cpp
  oblique_model.cpp
  oblique_impact.cpp
  verlet_collision.cpp
  convergence.cpp
  apparatus.cpp
  validity.cpp
  golden.cpp
  time_step.cpp
)
target_include_directories(tribo_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_verify PUBLIC tribo_numerics tribo_dem tribo_run tribo_input GSL::gsl)
