# tribo_separator: a free-fall electrostatic separator fed with a charger's product (trajectories
# between charged plates, the collection bins, grade and recovery per species). GSL: the adaptive
# Runge-Kutta integrator for trajectories with a drag law that has no closed form.
add_library(tribo_separator free_fall.cpp grade_recovery.cpp)
target_include_directories(tribo_separator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_separator PUBLIC GSL::gsl)
