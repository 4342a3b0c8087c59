# One library target per module, lowest layer first, as listed in modules.txt.
foreach(module IN LISTS ROBODYN_MODULES)
  add_subdirectory(${module})
endforeach()
