# The edges: config, performance files, output, readers, geodesy, DDS. Each subfolder
# is one concept with its own CMakeLists.txt.
set(parts config performance output traffic geodesy replay refly display)
if(TMA_GPU_ONLY)
  set(parts config)  # tma-bench reads the bench scenario; nothing else travels to the GPU machine
endif()
foreach(part ${parts})
  add_subdirectory(${part})
endforeach()
if(TMA_DDS)
  add_subdirectory(dds)
endif()
