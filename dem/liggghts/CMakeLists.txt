# tribo_liggghts_deck: a case as LIGGGHTS commands (pure; built and tested with or without LIGGGHTS).
add_library(tribo_liggghts_deck deck.cpp)
target_include_directories(tribo_liggghts_deck PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_liggghts_deck PUBLIC tribo_run tribo_input tribo_geometry fmt::fmt)

# tribo_liggghts: the LIGGGHTS engine (in-process, MPI), only where libliggghts-dev and MPI are found.
if(TRIBO_HAVE_LIGGGHTS)
  add_library(tribo_liggghts checkpoint.cpp contact_fix.cpp feed_fix.cpp liggghts_run.cpp)
  target_include_directories(tribo_liggghts PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(tribo_liggghts PUBLIC tribo_liggghts_deck tribo_charging tribo_run liggghts::liggghts
    MPI::MPI_CXX GSL::gsl fmt::fmt)
endif()
