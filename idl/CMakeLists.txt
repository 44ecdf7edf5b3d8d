shoal_idl_target(shoal_idl ${CMAKE_CURRENT_SOURCE_DIR}/shoal.idl)
add_library(shoal::idl ALIAS shoal_idl)
