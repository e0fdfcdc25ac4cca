# Backend selection is host code, built always; the CUDA backend only when a CUDA compiler
# was found (top-level check_language).
add_library(tma_backends STATIC backend_factory.cpp)
target_include_directories(tma_backends PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_backends PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_backends PUBLIC tma_core)

if(TMA_HAVE_CUDA)
  add_library(tma_gpu STATIC cuda_backend.cu)
  target_include_directories(tma_gpu PUBLIC ${CMAKE_SOURCE_DIR}/src)
  # Warnings are errors on the device side too (STYLE 12).
  target_compile_options(tma_gpu PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -Werror=all-warnings -Xcompiler=-Wall,-Wextra,-Werror -lineinfo>)
  # Fast transcendentals (__sinf, __expf, ...) trade a few ulps for speed; the equivalence
  # tests decide whether the plan stays the CPU's. Measured on one H100 (N 10, L 10,240,
  # J 100, block 128, same run): 2,036 ms plain, 1,163 ms fast; all GPU tests pass with both.
  option(TMA_CUDA_FAST_MATH "Build the CUDA backend with --use_fast_math" ON)
  if(TMA_CUDA_FAST_MATH)
    target_compile_options(tma_gpu PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--use_fast_math>)
  endif()
  target_link_libraries(tma_gpu PUBLIC tma_core CUDA::cudart_static)
  target_compile_definitions(tma_backends PUBLIC TMA_HAVE_CUDA=1)
  target_link_libraries(tma_backends PUBLIC tma_gpu)
endif()
