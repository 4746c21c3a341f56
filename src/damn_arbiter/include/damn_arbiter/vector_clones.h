#pragma once
// DAMN_VECTOR_CLONES on a hot loop's function: GCC compiles it twice, for AVX2 and for the
// baseline x86-64 (SSE2), and the loader picks the one the CPU runs (an ifunc). The binaries
// stay portable (no -march), and a coupled arbiter's 81 x 61 grid is fused at AVX2 width where
// the CPU has it. Without FMA, so that both clones round alike: results are bit-identical.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define DAMN_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define DAMN_VECTOR_CLONES
#endif
