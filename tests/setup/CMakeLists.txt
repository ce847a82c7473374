mps_add_gtest(NAME mps_setup_tests SOURCES test_particle_builder.cpp LIBS mps_setup)
