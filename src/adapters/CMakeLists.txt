# The edges: config, performance files, output, readers, geodesy, DDS. Each subfolder
# is one concept with its own CMakeLists.txt.
set(parts config performance output wind traffic geodesy replay)
if(TMA_GPU_ONLY)
  set(parts config)  # tma-bench reads the bench scenario; nothing else travels to the GPU machine
endif()
foreach(part ${parts})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(TMA_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()
