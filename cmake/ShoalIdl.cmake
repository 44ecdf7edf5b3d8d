# shoal_idl_target(NAME IDL): runs fastddsgen (with type information) on IDL at
# build time and wraps the generated sources into one static library NAME.
find_program(FASTDDSGEN fastddsgen REQUIRED)

function(shoal_idl_target name idl)
  get_filename_component(base ${idl} NAME_WE)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(generated
      ${out}/${base}.h ${out}/${base}.cxx
      ${out}/${base}PubSubTypes.h ${out}/${base}PubSubTypes.cxx
      ${out}/${base}TypeObject.h ${out}/${base}TypeObject.cxx)
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
    COMMAND ${CMAKE_COMMAND} -DFASTDDSGEN=${FASTDDSGEN} -DIDL=${idl} -DOUT=${out} -DBASE=${base}
            -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/RunFastddsgen.cmake
    DEPENDS ${idl} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/RunFastddsgen.cmake
    COMMENT "fastddsgen ${base}.idl"
    VERBATIM)
  add_library(${name} STATIC ${generated})
  target_include_directories(${name} SYSTEM PUBLIC ${out})
  target_link_libraries(${name} PUBLIC fastrtps fastcdr)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
