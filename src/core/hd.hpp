#pragma once
/// @file hd.hpp
/// @brief TMA_HD marks a function as callable from host and device code (ARCHITECTURE
/// decision 1): the model is written once and compiled by both g++ and nvcc.
#if defined(__CUDACC__)
#define TMA_HD __host__ __device__
#else
#define TMA_HD
#endif

/// TMA_ROLLED_LOOP before a loop keeps nvcc from unrolling it (for short loops of runtime
/// length, where the unrolled prologue costs more than it saves); the host compiler sees
/// nothing.
#if defined(__CUDA_ARCH__)
#define TMA_ROLLED_LOOP _Pragma("unroll 1")
#else
#define TMA_ROLLED_LOOP
#endif
