// Force-included into every firmware and fixed_point translation unit (see cmake/AiboFirmware.cmake).
//
// The standard headers firmware may use are included first; then the identifiers the firmware
// rules forbid are poisoned, so any later use of them in firmware source is a hard compile error:
//  - `float` and `double`: firmware is integer and fixed-point only (bit-exact on every target);
//  - the C heap (`malloc` and friends): firmware owns all its memory statically.
// Headers not listed here that would declare floating-point or heap functions (<cmath>, <vector>,
// <string>, ...) therefore fail to compile in firmware, which is the point. `operator new` cannot
// be poisoned (placement new is a keyword use); the link-level gate in FirmwareGate.cmake catches
// any reference to it.
#ifndef AIBO_FIRMWARE_PRELUDE_H
#define AIBO_FIRMWARE_PRELUDE_H
#ifdef __cplusplus
#include <algorithm>
#include <array>
#include <climits>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>
#endif
#pragma GCC poison float double
#pragma GCC poison malloc calloc realloc free aligned_alloc
#define AIBO_FIRMWARE_BUILD 1
#endif
