# Firmware: the code that runs on the robot. Each module is a subfolder with its own
# CMakeLists.txt declaring its libraries with aibo_firmware_library() (cmake/AiboFirmware.cmake).
# Firmware depends only on fixed_point and the HAL interfaces.
file(GLOB modules LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT modules)
# runtime first: every other module may depend on it.
list(REMOVE_ITEM modules runtime)
add_subdirectory(runtime)
foreach(m IN LISTS modules)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
