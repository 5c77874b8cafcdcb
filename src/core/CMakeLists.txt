bi_add_module(core INTERFACE PUBLIC_LIBS Eigen3::Eigen)
