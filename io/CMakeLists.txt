# tribo_io: what touches the process and the file system for every subcommand: result folders
# written atomically with their marker under a lock on their name (result_folder.h, destination_lock.h), tables as CSV, text and Markdown (table.h),
# signals turned into a clean stop (interrupt.h), programs started without a shell
# (child_process.h), progress lines with an ETA, the exit codes, and the one bounded reader of
# input files (input_file.h). Below input/ in the layers: it reads bytes, input/ gives them meaning.
add_library(tribo_io
  atomic_file.cpp
  table.cpp
  staged_directory.cpp
  destination_lock.cpp
  interrupt.cpp
  progress.cpp
  child_process.cpp
  input_file.cpp
)
target_include_directories(tribo_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_io PUBLIC fmt::fmt)
