# Integer-only fixed-point maths, usable from firmware (no heap, no floating point). Header-only:
# every firmware library that includes it compiles it with its own (firmware) flags.
aibo_firmware_library(aibo_fixed_point HEADER_ONLY)

# Instantiates every function and template of the headers with the firmware flags, so the MIPS
# firmware gate (allowed symbols only, no FPU instruction) checks the library's code itself, and
# its static_asserts are evaluated by each target's compiler. Nothing needs to link it.
aibo_firmware_library(aibo_fixed_point_check
  SOURCES src/fixed_point_check.cpp
  DEPENDS aibo_fixed_point)
