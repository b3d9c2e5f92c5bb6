# Hardware abstraction layer: interfaces (header-only, firmware may use them) and two backends,
# the OPEN-R style ERS-7 backend (firmware rules apply) and the host-simulator backend.
aibo_firmware_library(aibo_hal HEADER_ONLY DEPENDS aibo_fixed_point)

aibo_firmware_library(aibo_hal_ers7
  SOURCES ers7/platform_fatal.cpp
  DEPENDS aibo_hal aibo_fw_runtime)

add_library(aibo_hal_sim STATIC sim/platform_fatal.cpp)
target_link_libraries(aibo_hal_sim PUBLIC aibo_hal aibo_fw_runtime PRIVATE aibo_common_flags)
target_compile_options(aibo_hal_sim PRIVATE ${AIBO_WARNINGS})
