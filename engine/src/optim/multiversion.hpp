#pragma once
// Hot kernels are compiled twice on x86-64 with GCC: for the baseline and for x86-64-v3
// (AVX2 + FMA); the loader picks the best the CPU has (function multi-versioning, ifunc). Build
// with -DLGP_NO_MULTIVERSION to compare.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(LGP_NO_MULTIVERSION)
#define LGP_MULTIVERSION __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define LGP_MULTIVERSION
#endif
