# Experiments: the closed loop of runtime, simulator and navigator; the
# metrics; the tables; the HTML report.
add_library(norm_experiment system.cc binding.cc metrics.cc closed_loop.cc table.cc sweep.cc report.cc
                            provenance.cc merge.cc thesis.cc
                            ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc)
target_link_libraries(norm_experiment PUBLIC norm_runtime norm_nav norm_sim)
norm_warnings(norm_experiment)
find_package(Threads REQUIRED)
target_link_libraries(norm_experiment PRIVATE Threads::Threads)

# The report's plotting library comes from npm (experiment/report/package.json;
# tools/install-deps.sh runs `npm ci` there) and is bundled into the binary.
set(uplot ${CMAKE_CURRENT_SOURCE_DIR}/report/node_modules/uplot)
set(uplot_js "")
set(uplot_css "")
set(uplot_license "")
if(EXISTS ${uplot}/dist/uPlot.iife.min.js)
  set(uplot_js ${uplot}/dist/uPlot.iife.min.js)
  set(uplot_css ${uplot}/dist/uPlot.min.css)
  set(uplot_license ${uplot}/LICENSE)
else()
  message(WARNING "uPlot is not installed (tools/install-deps.sh runs `npm ci` in experiment/report): "
                  "`norm experiment` will not write reports")
endif()
set(page_js ${CMAKE_CURRENT_SOURCE_DIR}/report/report.js)
set(page_css ${CMAKE_CURRENT_SOURCE_DIR}/report/report.css)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc -DUPLOT_JS=${uplot_js}
          -DUPLOT_CSS=${uplot_css} -DUPLOT_LICENSE=${uplot_license} -DPAGE_JS=${page_js} -DPAGE_CSS=${page_css}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/report/embed.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/embed.cmake ${page_js} ${page_css} ${uplot_js} ${uplot_css}
  COMMENT "Bundling the report's plotting library and page script")
# A bundled library is one long string literal, longer than C++ promises to support (GCC and Clang take it).
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
