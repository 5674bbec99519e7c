tribo_study_library(calibration
  SOURCES calibrate_tables.cpp charging_table_rows.cpp single_contact_input.cpp single_contact.cpp
    area_consistent_kappa.cpp area_consistent_kappa_tables.cpp area_consistent_kappa_case.cpp
  LIBS tribo_study_core tribo_verify tribo_charging)
