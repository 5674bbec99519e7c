# tribo_surface: the numerics of a design study: a Kriging response surface with its variance
# and leave-one-out error (OpenTURNS, confined to kriging_surface.cpp: its headers compile
# slowly), the constrained optimum of a box (NLopt's COBYLA), the Pareto front of two objectives
# and the expected improvement. No physics; the headers expose Eigen and std types only.
add_library(tribo_surface
  kriging_surface.cpp
  pareto.cpp
  constrained_optimum.cpp
  expected_improvement.cpp
)
target_include_directories(tribo_surface PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_surface PUBLIC Eigen3::Eigen PRIVATE tribo_numerics OT NLopt::nlopt_cxx)
# In the sanitizer tree: OpenTURNS 1.20's MultiStart copies optimisation results whose history
# holds a bool never initialised; the copy constructor is inline, so it is compiled (and
# instrumented) here, and UBSan's bool check stops the fit on OpenTURNS's value. That one check is
# off for the one file that includes OpenTURNS; every other check stays on.
if(TRIBO_SANITIZE)
  set_source_files_properties(kriging_surface.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=bool)
endif()
