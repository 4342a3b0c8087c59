robodyn_test(robodyn_common_tests SOURCES allocation_counter_test.cc LIBS robodyn_common Eigen3::Eigen)
