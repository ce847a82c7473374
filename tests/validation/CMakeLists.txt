# Validation against theory and experiment. Long runs carry LABELS validation
# (opt-in: ctest -L validation); fast checks keep the default label.
# Append your own lines; do not reorder.

# kondo2007 surface tension: momentum conservation and the capillary dt (fast).
mps_add_gtest(NAME mps_surface_tension_tests SOURCES test_surface_tension_unit.cpp
              LIBS mps_time mps_setup)
# kondo2007 surface tension against theory: Laplace pressure, drop oscillation,
# square drop (minutes; opt-in).
mps_add_gtest(NAME mps_surface_tension_validation SOURCES test_surface_tension_validation.cpp
              LIBS mps_time mps_setup LABELS validation THREADS 2)
