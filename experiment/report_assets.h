// The report's bundled files, as strings (generated at build time by
// experiment/report/embed.cmake from uPlot's npm package and the page's own
// script and style sheet). Empty when the build has no uPlot.
#pragma once

namespace norm::exp::report_assets {
extern const char* const uplot_js;
extern const char* const uplot_css;
extern const char* const uplot_license;
extern const char* const page_js;
extern const char* const page_css;
}  // namespace norm::exp::report_assets
