/// @file itk_clang_compat.h
/// @brief Forced into every translation unit of the fuzz build (clang): Debian's ITK 5.2 was
/// configured with GCC, and its generated itk_compiler_detection.h stops with "Unsupported
/// compiler" for any other. The header only derives C++ feature macros (all true for C++17),
/// so it is read here once as if by GCC 12, then the real compiler identity comes back.
#pragma once

#pragma push_macro("__clang__")
#pragma push_macro("__GNUC__")
#pragma push_macro("__GNUC_MINOR__")
#undef __clang__
#undef __GNUC__
#undef __GNUC_MINOR__
#define __GNUC__ 12
#define __GNUC_MINOR__ 2
#include <itk_compiler_detection.h>
#pragma pop_macro("__GNUC_MINOR__")
#pragma pop_macro("__GNUC__")
#pragma pop_macro("__clang__")
