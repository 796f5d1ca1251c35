find_package(CLI11 REQUIRED)
add_executable(norm main.cc check_command.cc sarif.cc runtime_commands.cc json.cc sim_command.cc experiment_command.cc paths.cc)
target_link_libraries(norm PRIVATE norm_analysis norm_rete norm_sim norm_experiment CLI11::CLI11)
norm_warnings(norm)
