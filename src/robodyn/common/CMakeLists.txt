robodyn_module(common SOURCES bounded_file.cc interrupt.cc option_checks.cc printable.cc)
