# cmake -DOUT=file.cc -DROOT=dir -P Embed.cmake: writes a C++ file holding
# every .norm file under ROOT as a string, so the binary carries its stdlib.
file(GLOB_RECURSE files RELATIVE ${ROOT} ${ROOT}/*.norm)
list(SORT files)
set(body "// Generated from stdlib/ at build time. Do not edit.\n#include \"compiler/sema/stdlib.h\"\nnamespace norm {\nconst std::vector<StdlibFile>& stdlib_files() {\n  static const std::vector<StdlibFile> files = {\n")
foreach(f ${files})
  file(READ ${ROOT}/${f} text)
  string(REGEX REPLACE "\\.norm$" "" mod ${f})
  string(REPLACE "/" "." mod ${mod})
  string(APPEND body "    {\"${mod}\", \"${f}\", R\"norm_embed(${text})norm_embed\"},\n")
endforeach()
string(APPEND body "  };\n  return files;\n}\n}  // namespace norm\n")
file(WRITE ${OUT}.tmp "${body}")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
