# Runs fastddsgen and fails on any error it prints: fastddsgen 2.3 can exit 0
# after a parse error, which would leave stale generated code in the build.
file(REMOVE ${OUT}/${BASE}.h)
execute_process(
  COMMAND ${FASTDDSGEN} -cs -typeobject -replace -d ${OUT} ${IDL}
  OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR out MATCHES "error|Exception" OR NOT EXISTS ${OUT}/${BASE}.h)
  message(FATAL_ERROR "fastddsgen failed on ${IDL}:\n${out}")
endif()
