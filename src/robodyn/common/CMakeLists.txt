robodyn_module(common SOURCES bounded_file.cc interrupt.cc option_checks.cc printable.cc shared_library.cc
               PUBLIC_LIBS ${CMAKE_DL_LIBS})  # dlopen (shared_library.h)
