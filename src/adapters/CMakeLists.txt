# The edges: config, performance files, output, readers, geodesy, DDS. Each subfolder
# is one concept with its own CMakeLists.txt.
foreach(part config performance output wind traffic geodesy)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(TMA_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()
