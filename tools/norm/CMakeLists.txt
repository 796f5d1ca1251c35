find_package(CLI11 REQUIRED)
add_executable(norm main.cc check_command.cc sarif.cc)
target_link_libraries(norm PRIVATE norm_analysis CLI11::CLI11)
norm_warnings(norm)
