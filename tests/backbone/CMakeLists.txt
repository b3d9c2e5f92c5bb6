aibo_test(test_backbone
  SOURCES test_digest.cpp test_golden.cpp test_alloc_guard.cpp
  LIBS aibo_fw_runtime)
