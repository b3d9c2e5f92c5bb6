# Integer-only fixed-point maths, usable from firmware (no heap, no floating point).
aibo_firmware_library(aibo_fixed_point HEADER_ONLY)
