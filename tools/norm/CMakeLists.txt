find_package(CLI11 REQUIRED)
# The command line's readers and path rules, apart so that the unit tests
# and the fuzz targets run the code the command runs.
add_library(norm_cli_io STATIC json.cc facts.cc records.cc line_reader.cc paths.cc)
target_link_libraries(norm_cli_io PUBLIC norm_runtime norm_experiment norm_diag)
norm_warnings(norm_cli_io)
add_executable(norm main.cc check_command.cc sarif.cc runtime_commands.cc sim_command.cc experiment_command.cc
                    interrupt.cc)
target_link_libraries(norm PRIVATE norm_cli_io norm_analysis norm_rete norm_sim norm_experiment CLI11::CLI11)
norm_warnings(norm)
