bi_add_module(core INTERFACE)
