find_package(CLI11 REQUIRED)
# The command line's readers and path rules, apart so that the unit tests
# and the fuzz targets run the code the command runs.
add_library(norm_cli_io STATIC json.cc facts.cc records.cc line_reader.cc paths.cc data_dir.cc)
target_link_libraries(norm_cli_io PUBLIC norm_runtime norm_experiment norm_diag)
norm_warnings(norm_cli_io)
# The norm the build makes finds its data in the tree it was built from.
set_source_files_properties(data_dir.cc PROPERTIES COMPILE_DEFINITIONS
                            "NORM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";NORM_BUILT_BINARY=\"$<TARGET_FILE:norm>\"")
add_executable(norm main.cc cli_front.cc norm_source.cc check_command.cc test_command.cc sarif.cc runtime_commands.cc sim_command.cc experiment_command.cc soar_command.cc
                    interrupt.cc)
target_link_libraries(norm PRIVATE norm_cli_io norm_soar norm_analysis norm_rete norm_sim norm_experiment CLI11::CLI11)
norm_warnings(norm)
