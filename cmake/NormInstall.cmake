# `cmake --install`: the norm command, the public headers, the libraries of
# norm::runtime and norm::compiler with a package config (find_package(norm))
# and a pkg-config file, and the data the command's defaults name (the
# stdlib, the shipped norms, the office scenarios) under share/norm.
include(CMakePackageConfigHelpers)

get_property(norm_libraries GLOBAL PROPERTY NORM_PUBLIC_LIBRARIES)
install(TARGETS norm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${norm_libraries} EXPORT normTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/norm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT normTargets NAMESPACE norm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/norm)

set(NORM_CONFIG_JIT ${NORM_ENABLE_JIT})
get_property(NORM_LLVM_LIBRARY GLOBAL PROPERTY NORM_LLVM_LIBRARY)  # runtime/CMakeLists.txt
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/normConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/normConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/norm
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/normConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/normConfig.cmake ${PROJECT_BINARY_DIR}/normConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/norm)

# pkg-config: the libraries are static, so Libs names all of them, in link
# order, and what they need (Requires.private / Libs.private for the JIT).
set(NORM_PC_LLVM "${NORM_LLVM_LIBRARY}")  # the JIT's LLVM, by its file
file(RELATIVE_PATH NORM_PC_UP /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(${PROJECT_SOURCE_DIR}/cmake/norm.pc.in ${PROJECT_BINARY_DIR}/norm.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/norm.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# Data, where the installed command looks for it (tools/norm/data_dir.cc).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/stdlib ${PROJECT_SOURCE_DIR}/norms
        DESTINATION ${CMAKE_INSTALL_DATADIR}/norm)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/office ${PROJECT_SOURCE_DIR}/examples/pedsim
        DESTINATION ${CMAKE_INSTALL_DATADIR}/norm/examples)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/embed DESTINATION ${CMAKE_INSTALL_DATADIR}/norm/examples)
