# core/so3.hpp (header only): skew/vee, exp_so3, so3_defect against Eigen and closed forms.
swarmsim_add_test(test_core_so3 SOURCES test_so3.cpp LIBS swarmsim_core LABELS unit)
