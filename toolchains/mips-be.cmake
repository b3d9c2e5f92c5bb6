# Big-endian 32-bit MIPS: not a robot, a byte-order check. Every golden digest must come out the
# same here as on the little-endian host and ERS-7 builds. Toolchain facts only.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR mips)

set(CMAKE_C_COMPILER mips-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER mips-linux-gnu-g++)
set(CMAKE_AR mips-linux-gnu-ar CACHE FILEPATH "")
set(CMAKE_RANLIB mips-linux-gnu-ranlib CACHE FILEPATH "")
set(CMAKE_NM mips-linux-gnu-nm CACHE FILEPATH "")
set(CMAKE_OBJDUMP mips-linux-gnu-objdump CACHE FILEPATH "")
set(AIBO_SIZE_TOOL mips-linux-gnu-size CACHE FILEPATH "size(1) for the target")

set(CMAKE_FIND_ROOT_PATH /usr/mips-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-mips -L /usr/mips-linux-gnu)
set(AIBO_TARGET mips-be CACHE STRING "Target this build is for" FORCE)
