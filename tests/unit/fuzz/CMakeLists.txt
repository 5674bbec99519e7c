# Fuzz test of the input files through the real tribo program (tests/unit/fuzz/test_fuzz.cpp); one
# ctest entry per input family, as for the other Boost.Test executables.
add_executable(test_fuzz
  test_fuzz.cpp corpus.cpp scenario.cpp oracle.cpp child_process.cpp
  file_mutants.cpp size_mutants.cpp toml_mutants.cpp csv_mutants.cpp toml_lines.cpp csv_lines.cpp input_spec.cpp)
target_link_libraries(test_fuzz PRIVATE Boost::unit_test_framework)
add_dependencies(test_fuzz tribo)
# A sound run takes well under a second in the release tree and a few in the sanitizer tree;
# the limit only has to tell a hang from a run.
if(TRIBO_SANITIZE)
  set(fuzz_timeout 40)
else()
  set(fuzz_timeout 10)
endif()
target_compile_definitions(test_fuzz PRIVATE
  TRIBO_TEST_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
  TRIBO_EXECUTABLE="$<TARGET_FILE:tribo>"
  TRIBO_FUZZ_TIMEOUT_S=${fuzz_timeout})
foreach(suite IN ITEMS corpus_size case_files materials_file charging_tables dem_statistics signal_during_load)
  add_test(NAME fuzz.${suite} COMMAND test_fuzz --run_test=${suite} --log_level=message)
endforeach()
