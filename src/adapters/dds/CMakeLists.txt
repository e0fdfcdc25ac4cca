# The DDS edge: IDL types (generated here at build time), QoS profiles, RAII roles and the
# converters between IDL and core types. Only this folder includes Fast DDS headers.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(TMA_FASTDDSGEN fastddsgen REQUIRED)

# fastddsgen writes into the build tree, never into idl/ (STYLE 9).
set(TMA_IDL_DIR ${CMAKE_SOURCE_DIR}/idl)
set(TMA_IDL_OUT ${CMAKE_BINARY_DIR}/generated/tma_idl)
set(TMA_IDL_TMP ${CMAKE_BINARY_DIR}/generated/tmp)
set(TMA_IDL_NAMES aircraft_state advisory service_status surveillance_frame)
set(TMA_IDL_SOURCES "")
foreach(name ${TMA_IDL_NAMES})
  set(outputs ${TMA_IDL_OUT}/${name}.cxx ${TMA_IDL_OUT}/${name}.h
              ${TMA_IDL_OUT}/${name}PubSubTypes.cxx ${TMA_IDL_OUT}/${name}PubSubTypes.h)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${TMA_IDL_OUT} ${TMA_IDL_TMP}
    COMMAND ${TMA_FASTDDSGEN} -replace -t ${TMA_IDL_TMP} -d ${TMA_IDL_OUT} ${TMA_IDL_DIR}/${name}.idl
    DEPENDS ${TMA_IDL_DIR}/${name}.idl
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND TMA_IDL_SOURCES ${outputs})
endforeach()

# Generated code: its own target, without our -Werror (we do not own its warnings).
add_library(tma_dds_types STATIC ${TMA_IDL_SOURCES})
target_include_directories(tma_dds_types SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(tma_dds_types PUBLIC fastcdr fastrtps)
set_target_properties(tma_dds_types PROPERTIES POSITION_INDEPENDENT_CODE ON)

# IDL <-> core converters: need the generated types and Fast CDR, no DDS participant, so
# their tests run without any middleware traffic.
add_library(tma_adapters_dds_conversion STATIC
  advisory_conversion.cpp
  frame_conversion.cpp
  heading_conversion.cpp
  key_payload.cpp
  state_conversion.cpp
  status_conversion.cpp
)
target_include_directories(tma_adapters_dds_conversion PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_adapters_dds_conversion PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_adapters_dds_conversion PUBLIC tma_core tma_dds_types)

# RAII roles: participant, typed writers and readers with a WaitSet thread.
add_library(tma_adapters_dds STATIC
  domain.cpp
  endpoints.cpp
  security.cpp
)
target_include_directories(tma_adapters_dds PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_adapters_dds PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_adapters_dds PUBLIC tma_adapters_dds_conversion PRIVATE fastrtps Threads::Threads)
