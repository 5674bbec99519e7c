# tribo_io: what touches the process and the file system for every subcommand: result folders
# written atomically with their marker (output.h), signals turned into a clean stop (interrupt.h),
# progress lines with an ETA, the exit codes, and the one bounded reader of input files
# (input_file.h). Below cases/ in the layers: it reads bytes, cases/ gives them meaning.
add_library(tribo_io
  output.cpp
  interrupt.cpp
  progress.cpp
  input_file.cpp
)
target_include_directories(tribo_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_io PUBLIC fmt::fmt)
