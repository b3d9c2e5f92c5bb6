# Sony ERS-7 (Aibo): little-endian MIPS, RM7000-class CPU at 576 MHz, o32 ABI.
# Toolchain facts only (compiler, target CPU, how to run target binaries); project flags live in
# the project's CMake. See docs/ARCHITECTURE.md and ../shared/docs/ers7-target.md.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR mipsel)

set(CMAKE_C_COMPILER mipsel-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER mipsel-linux-gnu-g++)
set(CMAKE_AR mipsel-linux-gnu-ar CACHE FILEPATH "")
set(CMAKE_RANLIB mipsel-linux-gnu-ranlib CACHE FILEPATH "")
set(CMAKE_NM mipsel-linux-gnu-nm CACHE FILEPATH "")
set(CMAKE_OBJDUMP mipsel-linux-gnu-objdump CACHE FILEPATH "")
set(AIBO_SIZE_TOOL mipsel-linux-gnu-size CACHE FILEPATH "size(1) for the target")

# The robot's CPU: RM7000 (MIPS IV), 32-bit ABI, no branch-likely instructions.
set(CMAKE_C_FLAGS_INIT "-march=rm7000 -mabi=32 -mno-branch-likely")
set(CMAKE_CXX_FLAGS_INIT "-march=rm7000 -mabi=32 -mno-branch-likely")
# Debian's mipsel libraries are MIPS32r2; linking rm7000 objects against them needs this.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,--no-warn-mismatch")

set(CMAKE_FIND_ROOT_PATH /usr/mipsel-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-mipsel -L /usr/mipsel-linux-gnu)
set(AIBO_TARGET ers7 CACHE STRING "Target this build is for" FORCE)
