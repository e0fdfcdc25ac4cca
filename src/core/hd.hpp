#pragma once
/// @file hd.hpp
/// @brief TMA_HD marks a function as callable from host and device code (ARCHITECTURE
/// decision 1): the model is written once and compiled by both g++ and nvcc.
#if defined(__CUDACC__)
#define TMA_HD __host__ __device__
#else
#define TMA_HD
#endif
