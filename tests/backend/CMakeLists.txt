mps_add_gtest(NAME mps_gpu_tests SOURCES test_gpu_crosscheck.cpp LIBS mps_time mps_setup
  LABELS gpu THREADS 2)
