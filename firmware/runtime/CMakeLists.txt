aibo_firmware_library(aibo_fw_runtime
  SOURCES src/fatal.cpp src/cxa_runtime.cpp
  DEPENDS aibo_fixed_point)
