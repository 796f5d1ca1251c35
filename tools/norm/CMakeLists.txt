find_package(CLI11 REQUIRED)
add_executable(norm main.cc check_command.cc)
target_link_libraries(norm PRIVATE norm_sema CLI11::CLI11)
norm_warnings(norm)
