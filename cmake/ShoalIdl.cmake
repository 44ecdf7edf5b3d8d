# shoal_idl_target(NAME IDL [PLAIN]): runs fastddsgen on IDL at build time and
# wraps the generated sources into one static library NAME. With type
# information (TypeObjects), as Shoal's own types; PLAIN: without, as a Fast DDS
# program that is not Shoal would have them (the interop tests).
find_program(FASTDDSGEN fastddsgen REQUIRED)

function(shoal_idl_target name idl)
  cmake_parse_arguments(arg "PLAIN" "" "" ${ARGN})
  get_filename_component(base ${idl} NAME_WE)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated-${name})
  set(generated
      ${out}/${base}.h ${out}/${base}.cxx
      ${out}/${base}PubSubTypes.h ${out}/${base}PubSubTypes.cxx)
  set(plain 0)
  if(arg_PLAIN)
    set(plain 1)
  else()
    list(APPEND generated ${out}/${base}TypeObject.h ${out}/${base}TypeObject.cxx)
  endif()
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
    COMMAND ${CMAKE_COMMAND} -DFASTDDSGEN=${FASTDDSGEN} -DIDL=${idl} -DOUT=${out} -DBASE=${base}
            -DPLAIN=${plain}
            -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/RunFastddsgen.cmake
    DEPENDS ${idl} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/RunFastddsgen.cmake
    COMMENT "fastddsgen ${base}.idl"
    VERBATIM)
  add_library(${name} STATIC ${generated})
  target_include_directories(${name} SYSTEM PUBLIC ${out})
  target_link_libraries(${name} PUBLIC fastrtps fastcdr)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # Fast DDS 2.9's types/TypesBase.h template operator== makes Fast CDR's
  # Endianness comparisons ambiguous under C++20's reversed operators for
  # clang (the fuzz build); the generated code is C++11, so it is compiled as 17.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set_target_properties(${name} PROPERTIES CXX_STANDARD 17)
  endif()
endfunction()
