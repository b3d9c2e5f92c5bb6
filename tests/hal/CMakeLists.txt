aibo_test(test_hal_interfaces
  SOURCES test_frame_view.cpp test_joint_limits.cpp
  LIBS aibo_hal aibo_hal_demo)

aibo_test(test_hal_sim
  SOURCES test_sim_backend.cpp
  LIBS aibo_hal_sim aibo_hal_demo)

if(TARGET aibo_openr_shim)
  aibo_test(test_hal_ers7
    SOURCES test_ms_storage.cpp test_openr_decode.cpp test_openr_binding.cpp
    LIBS aibo_hal_ers7 aibo_openr_shim aibo_hal_demo)
  target_compile_definitions(test_hal_ers7 PRIVATE
    AIBO_HAL_OPENR_DIR="${PROJECT_SOURCE_DIR}/hal/ers7/openr")
endif()
