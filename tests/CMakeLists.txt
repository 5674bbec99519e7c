# Boost.Test executables; one ctest entry per suite (--run_test=SUITE) for readable reports.
# unit/: input files, command line, result folders, plots, the fuzz test; physics/: the physics
# libraries against analytic solutions, conservation laws and published numbers; regression/:
# golden answers (verify/golden/*.out) and the digests of every shipped DEM case; support/: what
# the tests share (running the program).
add_library(tribo_test_support STATIC support/run_tribo.cpp support/scratch.cpp)
target_include_directories(tribo_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(tribo_test_support PRIVATE TRIBO_EXECUTABLE="$<TARGET_FILE:tribo>")
function(tribo_test_executable name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;SUITES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Boost::unit_test_framework)
  # GCC 12 reports a false -Wrestrict inside std::string's operator+ when it inlines
  # BOOST_DATA_TEST_CASE's name generation (GCC bug 105329); nothing of ours is involved.
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  target_compile_definitions(${name} PRIVATE
    TRIBO_TEST_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
    TRIBO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    TRIBO_EXECUTABLE="$<TARGET_FILE:tribo>")
  foreach(suite ${T_SUITES})
    add_test(NAME ${name}.${suite} COMMAND ${name} --run_test=${suite} --log_level=message)
  endforeach()
endfunction()

tribo_test_executable(test_contact
  SOURCES physics/test_contact_kernels.cpp
  LIBS tribo_dem tribo_contact_samples tribo_verify GSL::gsl
  SUITES effective_properties hertz_kernels damping_kernels tangential_kernels contact_law lane_kernels)

tribo_test_executable(test_verify
  SOURCES physics/test_verify.cpp physics/test_verify_sweeps.cpp physics/test_verify_coulomb.cpp regression/test_verify_golden.cpp
  LIBS tribo_verify GSL::gsl
  SUITES undamped_hertz damped_restitution energy verlet_order oblique_sliding apparatus event_sweeps coulomb_sweeps golden_answers)

tribo_test_executable(test_verify_cli
  SOURCES unit/test_verify_cli.cpp
  LIBS tribo_test_support tribo_input
  SUITES verify_input_validity)
add_dependencies(test_verify_cli tribo)

tribo_test_executable(test_inputs
  SOURCES unit/test_inputs.cpp
  LIBS tribo_test_support tribo_input
  SUITES material_file command_line)
add_dependencies(test_inputs tribo)

tribo_test_executable(test_limits
  SOURCES unit/test_limits.cpp
  LIBS tribo_test_support tribo_study
  SUITES step_budget case_ranges unit_slips case_materials verify_options shipped_cases)
add_dependencies(test_limits tribo)

tribo_test_executable(test_run_outcomes
  SOURCES unit/test_run_outcomes.cpp
  LIBS tribo_test_support tribo_study GSL::gsl
  SUITES run_outcomes)
add_dependencies(test_run_outcomes tribo)

tribo_test_executable(test_unpublished
  SOURCES unit/test_unpublished.cpp
  LIBS tribo_input tribo_charging
  SUITES declared_inputs)

tribo_test_executable(test_surface
  SOURCES physics/test_surface.cpp
  LIBS tribo_surface tribo_numerics
  SUITES kriging leave_one_out determinism constrained_optimum pareto expected_improvement_closed_form)

tribo_test_executable(test_separator
  SOURCES physics/test_separator.cpp
  LIBS tribo_separator
  SUITES free_fall grade_recovery)

tribo_test_executable(test_separate
  SOURCES unit/test_separate.cpp
  LIBS tribo_test_support tribo_input
  SUITES separator_files separation)
add_dependencies(test_separate tribo)

tribo_test_executable(test_design
  SOURCES unit/test_design.cpp
  LIBS tribo_test_support tribo_study
  SUITES design_files constraints resume)
add_dependencies(test_design tribo)

add_subdirectory(physics/geometry)
add_subdirectory(unit/plots)

tribo_test_executable(test_engine
  SOURCES physics/test_engine.cpp
  LIBS tribo_study tribo_run tribo_records tribo_verify
  SUITES engine_physics charger_run case_validation parallel_runs contact_statistics)

tribo_test_executable(test_baffle_segments
  SOURCES physics/test_baffle_segments.cpp
  LIBS tribo_run tribo_charging tribo_input tribo_study_design
  SUITES segment_run segment_near_field segment_case_keys)

tribo_test_executable(test_insertion
  SOURCES physics/test_insertion.cpp
  LIBS tribo_run tribo_input GSL::gsl
  SUITES region_fill holdup_target stream_feed restart_of_every_mode feed_input)

tribo_test_executable(test_resume
  SOURCES unit/test_resume.cpp
  LIBS tribo_test_support tribo_run tribo_input
  SUITES resume resume_liggghts dem_all)
add_dependencies(test_resume tribo)

tribo_test_executable(test_calibration
  SOURCES physics/test_calibration.cpp
  LIBS tribo_study tribo_charging
  SUITES eq15_fit paper_tables)

tribo_test_executable(test_charging
  SOURCES physics/test_charging.cpp
  LIBS tribo_charging tribo_dem
  SUITES transfer_kernels charging_in_the_dem near_field_suite electrostatic_forces)

tribo_test_executable(test_samples
  SOURCES physics/test_samples.cpp
  LIBS tribo_study tribo_charging
  SUITES sample_cases comparison)

tribo_test_executable(test_reduced
  SOURCES physics/test_reduced.cpp
  LIBS tribo_reduced tribo_input GSL::gsl
  SUITES moment_equations monte_carlo predictor population dem_statistics feed_and_uncertainty exchange_moment_equations)

tribo_test_executable(test_paper
  SOURCES physics/test_paper.cpp
  LIBS tribo_study tribo_plots GSL::gsl
  SUITES paper_report paper_errors shipped_results)

tribo_test_executable(test_paper_agreement
  SOURCES unit/test_paper_agreement.cpp
  LIBS tribo_study
  SUITES paper_counts)

tribo_test_executable(test_reliability
  SOURCES unit/test_reliability.cpp
  LIBS tribo_test_support tribo_input
  SUITES case_limits provenance_toml result_folders interruption)
add_dependencies(test_reliability tribo)

tribo_test_executable(test_result_folders
  SOURCES unit/test_result_folders.cpp
  LIBS tribo_test_support tribo_io
  SUITES cleanup_is_by_state_and_writer one_writer_per_destination staging_names kills_at_random_moments)
add_dependencies(test_result_folders tribo)

# Signals to the studies that write several parts (dem-results, paper --fresh, sweep, fit) and
# to the LIGGGHTS engine under mpirun (2 ranks, as root in CI: Open MPI's root variables).
tribo_test_executable(test_interrupt_studies
  SOURCES unit/test_interrupt_studies.cpp
  LIBS tribo_test_support
  SUITES multi_part_studies)
add_dependencies(test_interrupt_studies tribo)
# 200 kills (SIGKILL, SIGTERM) of dem with checkpoints and resumes, sweep and paper --fresh at
# seeded random times; a quarter of them in the sanitizer tree, several times slower.
tribo_test_executable(test_kill_campaign
  SOURCES unit/test_kill_campaign.cpp
  LIBS tribo_test_support
  SUITES kill_campaign)
add_dependencies(test_kill_campaign tribo)
if(TRIBO_SANITIZE)
  target_compile_definitions(test_kill_campaign PRIVATE TRIBO_KILLS_SCALE=4)
endif()
if(TRIBO_HAVE_LIGGGHTS AND NOT TRIBO_SANITIZE)
  target_compile_definitions(test_interrupt_studies PRIVATE TRIBO_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_test(NAME test_interrupt_studies.liggghts_signal
    COMMAND test_interrupt_studies --run_test=liggghts_signal --log_level=message)
  set_tests_properties(test_interrupt_studies.liggghts_signal PROPERTIES PROCESSORS 2
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

tribo_test_executable(test_near_field
  SOURCES physics/test_near_field.cpp
  LIBS tribo_charging
  SUITES near_field_sources screening_test)

tribo_test_executable(test_regression
  SOURCES regression/test_regression.cpp
  LIBS tribo_study
  SUITES dem_cases)
target_compile_definitions(test_regression PRIVATE TRIBO_TEST_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/regression")

tribo_test_executable(test_csv_input
  SOURCES unit/test_csv_input.cpp
  LIBS tribo_reduced tribo_input
  SUITES number_parsing csv_reading paper_tables dem_files executable)
add_dependencies(test_csv_input tribo)

add_subdirectory(unit/fuzz)

tribo_test_executable(test_input_file
  SOURCES unit/test_input_file.cpp
  LIBS tribo_input
  SUITES regular_files_only toml_structure interrupted_load)

tribo_test_executable(test_single_contact
  SOURCES physics/test_single_contact.cpp
  LIBS tribo_study tribo_charging tribo_test_support
  SUITES single_contact_fit area_consistent single_contact_errors calibrate_cli)
add_dependencies(test_single_contact tribo)

tribo_test_executable(test_fit_numerics
  SOURCES unit/test_fit_numerics.cpp unit/test_calibration_targets.cpp
  LIBS tribo_numerics tribo_input GSL::gsl
  SUITES morris_screening evaluation_cache least_squares_fit response_surface calibration_targets)

tribo_test_executable(test_sensitivity
  SOURCES unit/test_sensitivity.cpp
  LIBS tribo_study tribo_test_support
  SUITES sensitivity_effects sensitivity_resume sensitivity_errors)
add_dependencies(test_sensitivity tribo)

tribo_test_executable(test_fit_study
  SOURCES unit/test_fit_study.cpp
  LIBS tribo_study
  SUITES fit_recovers_inputs fit_errors)

tribo_test_executable(test_liggghts_deck
  SOURCES unit/test_liggghts_deck.cpp
  LIBS tribo_liggghts_deck tribo_input tribo_run tribo_study tribo_test_support
  SUITES liggghts_deck liggghts_command_line)
add_dependencies(test_liggghts_deck tribo)

tribo_test_executable(test_run_outcome
  SOURCES unit/test_run_outcome.cpp
  LIBS tribo_study tribo_test_support
  SUITES incomplete_runs dem_case_match shell_free)
add_dependencies(test_run_outcome tribo)

# The LIGGGHTS engine under MPI on 1 and 2 ranks (outside the sanitizer tree: the Debian MPI and
# LIGGGHTS libraries are not instrumented). CI runs as root, which Open MPI refuses unless told
# otherwise by its documented variables: set for these tests only.
if(TRIBO_HAVE_LIGGGHTS AND NOT TRIBO_SANITIZE)
  add_executable(test_liggghts_mpi physics/test_liggghts_mpi.cpp)
  target_link_libraries(test_liggghts_mpi PRIVATE tribo_study tribo_liggghts Boost::unit_test_framework)
  target_compile_options(test_liggghts_mpi PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  target_compile_definitions(test_liggghts_mpi PRIVATE TRIBO_TEST_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
  foreach(n 1 2)
    add_test(NAME liggghts_mpi.ranks_${n}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --oversubscribe $<TARGET_FILE:test_liggghts_mpi> --log_level=message)
    set_tests_properties(liggghts_mpi.ranks_${n} PROPERTIES PROCESSORS ${n} COST 1000  # the longest: started first
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endforeach()
endif()

tribo_test_executable(test_vtu
  SOURCES unit/test_vtu.cpp
  LIBS tribo_records
  SUITES vtu_output)

tribo_test_executable(test_tables
  SOURCES unit/test_tables.cpp
  LIBS tribo_io
  SUITES column_tables)

# Structural facts of the source tree: one-way includes between the layers, and the size limits of
# functions in study/ and of folders (tools/layout-check.py). Either fails on a violation.
add_test(NAME layout.include_graph COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/include-graph.py WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME layout.sizes COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/layout-check.py WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Every repository path README.md and docs/*.md name exists (tools/doc-paths.py).
add_test(NAME layout.doc_paths COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/doc-paths.py WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
