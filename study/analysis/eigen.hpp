#pragma once
// Eigen for the analyses. With -march=native on an AVX-512 machine, GCC 12
// reports -Wmaybe-uninitialized inside its own avx512fintrin.h (the
// deliberately undefined placeholder vectors of the extract/reduce
// intrinsics that Eigen's reductions inline). The report is false, so it is
// silenced for these headers only. Include this before any other Eigen header.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
