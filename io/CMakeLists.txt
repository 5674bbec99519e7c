# tribo_io: what touches the process and the file system for every subcommand: result folders
# written atomically with their marker under a lock on their name (output.h, destination_lock.h), signals turned into a clean stop (interrupt.h),
# progress lines with an ETA, the exit codes.
add_library(tribo_io
  output.cpp
  staged_directory.cpp
  destination_lock.cpp
  interrupt.cpp
  progress.cpp
  child_process.cpp
)
target_include_directories(tribo_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_io PUBLIC tribo_cases fmt::fmt)
