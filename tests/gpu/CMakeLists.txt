# CPU-vs-GPU equivalence: built wherever the CUDA backend is; each test skips with the
# reason when no GPU is present (CI), and runs on the GPU machine (tools/gpu-check).
if(TMA_HAVE_CUDA)
  add_library(tma_model_probe STATIC model_probe.cu model_probe_host.cpp)
  target_include_directories(tma_model_probe PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(tma_model_probe PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -Werror=all-warnings -Xcompiler=-Wall,-Wextra,-Werror>
    $<$<COMPILE_LANGUAGE:CXX>:${TMA_WARNINGS}>)
  if(TMA_CUDA_FAST_MATH)  # probe the model functions as the backend compiles them
    target_compile_options(tma_model_probe PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--use_fast_math>)
  endif()
  target_link_libraries(tma_model_probe PUBLIC tma_core CUDA::cudart_static)
  tma_add_test(test_gpu SOURCES test_gpu_equivalence.cpp LIBS tma_backends tma_model_probe)
endif()
