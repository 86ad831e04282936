# Unit tests of librigid: analytic mass properties and rigid-body dynamics.
evtol_catch_test(rigid_tests
  SOURCES
    test_box_inertia.cpp
    test_euler_angles.cpp
    test_integrator_order.cpp
    test_model_validation.cpp
    test_newton_euler.cpp
    test_quaternion_maps.cpp
    test_shape_convergence.cpp
    test_surface_errors.cpp
    test_surface_transforms.cpp
    test_torque_free.cpp
    test_translation.cpp
    test_wrench_frames.cpp
  LIBS evtol::rigid
  LABELS unit)
