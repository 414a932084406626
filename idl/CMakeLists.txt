# C++ for the IDL types, generated at build time by fastddsgen (never committed).
set(TETHER_IDL ${CMAKE_CURRENT_SOURCE_DIR}/tether.idl)
set(TETHER_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(TETHER_GEN_SOURCES
  ${TETHER_GEN_DIR}/tether.cxx
  ${TETHER_GEN_DIR}/tetherPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${TETHER_GEN_SOURCES} ${TETHER_GEN_DIR}/tether.h ${TETHER_GEN_DIR}/tetherPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${TETHER_GEN_DIR}
  COMMAND ${FASTDDSGEN} -d ${TETHER_GEN_DIR} -replace ${TETHER_IDL}
  DEPENDS ${TETHER_IDL}
  COMMENT "fastddsgen tether.idl"
  VERBATIM)
add_library(tether_idl ${TETHER_GEN_SOURCES})
# Generated code: include it as a system header so its style does not drown our warnings.
target_include_directories(tether_idl SYSTEM PUBLIC ${TETHER_GEN_DIR})
target_link_libraries(tether_idl PUBLIC fastcdr fastrtps)
