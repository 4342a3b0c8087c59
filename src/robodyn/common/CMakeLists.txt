robodyn_module(common)
