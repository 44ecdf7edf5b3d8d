# Runs fastddsgen and fails on any error it prints: fastddsgen 2.3 can exit 0
# after a parse error, which would leave stale generated code in the build.
file(REMOVE ${OUT}/${BASE}.h)
set(typeobject -typeobject)
if(PLAIN)
  set(typeobject)  # as a Fast DDS program that is not Shoal: no TypeObjects
endif()
# Its own temporary folder: fastddsgen preprocesses into <tmp>/<name>.idl.cc,
# /tmp by default, so two runs on one IDL at once (Shoal's types and the plain
# ones of tests/interop, or two build trees) parsed each other's half-written
# file and generated truncated code.
file(MAKE_DIRECTORY ${OUT}/fastddsgen-tmp)
execute_process(
  COMMAND ${FASTDDSGEN} -cs ${typeobject} -replace -t ${OUT}/fastddsgen-tmp -d ${OUT} ${IDL}
  OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR out MATCHES "error|Exception" OR NOT EXISTS ${OUT}/${BASE}.h)
  message(FATAL_ERROR "fastddsgen failed on ${IDL}:\n${out}")
endif()
if(PLAIN)
  return()
endif()
# Every generated constructor registers all TypeObjects again ("Just to
# register all known types"): a locked map walk per message, most of an
# in-process run's time. Shoal registers them once per process before its
# first participant (register_types_once, comm/participant.cpp), so the
# constructors' calls go; failing loudly if the generator's code changes.
file(READ ${OUT}/${BASE}.cxx src)
set(call "    // Just to register all known types\n    register${BASE}Types();\n")
string(FIND "${src}" "${call}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${OUT}/${BASE}.cxx: no constructor calls register${BASE}Types(); "
                      "fastddsgen's output changed, see cmake/RunFastddsgen.cmake")
endif()
string(REPLACE "${call}" "    // TypeObjects: registered once per process (register_types_once)\n" src "${src}")
file(WRITE ${OUT}/${BASE}.cxx "${src}")
