# The runtime: it runs compiled networks and needs nothing of the compiler.
add_library(norm_runtime network.cc rete.cc decide.cc agent.cc frame.cc explain.cc normc.cc dump.cc)
target_include_directories(norm_runtime PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(norm_runtime PUBLIC fmt::fmt)
norm_warnings(norm_runtime)
