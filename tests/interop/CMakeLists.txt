# A plain Fast DDS 2.9 program, not Shoal: Shoal's types generated without
# TypeObjects, and a type of its own. It links no Shoal library (Shoal's types
# under the same names would be an ODR violation), only Fast DDS.
shoal_idl_target(shoal_idl_plain ${PROJECT_SOURCE_DIR}/idl/shoal.idl PLAIN)
shoal_idl_target(foreign_idl ${CMAKE_CURRENT_SOURCE_DIR}/hello.idl PLAIN)
add_executable(shoal-test-foreign-fastdds foreign_fastdds.cpp)
target_link_libraries(shoal-test-foreign-fastdds PRIVATE shoal_idl_plain foreign_idl shoal::warnings)
