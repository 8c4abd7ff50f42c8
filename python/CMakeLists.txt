# The Python module `covnav` (docs/python.md): pybind11 bindings over the public headers of
# covnav::prediction, covnav::collision, covnav::planner and covnav::navigation. Nothing in the
# tree depends on it. Built into build/python/covnav (PYTHONPATH=build/python) and installed to
# <prefix>/${COVNAV_PYTHON_INSTALL_DIR}/covnav.
pybind11_add_module(covnav_python MODULE
  src/module.cpp
  src/arrays.cpp
  src/options.cpp
  src/prediction_bindings.cpp
  src/planner_bindings.cpp
  src/navigation_bindings.cpp)
target_link_libraries(covnav_python PRIVATE covnav::prediction covnav::collision covnav::planner
  covnav::navigation)
target_compile_features(covnav_python PRIVATE cxx_std_17)
target_compile_options(covnav_python PRIVATE -Wall -Wextra)
set(covnav_python_dir ${PROJECT_BINARY_DIR}/python/covnav)
set_target_properties(covnav_python PROPERTIES
  OUTPUT_NAME _covnav
  LIBRARY_OUTPUT_DIRECTORY ${covnav_python_dir})
# The pure-Python layer beside the extension, in the build tree as in the installed package.
set(covnav_python_sources covnav/__init__.py)
foreach(file IN LISTS covnav_python_sources)
  configure_file(${file} ${PROJECT_BINARY_DIR}/python/${file} COPYONLY)
endforeach()

# Installed: the libraries are in <prefix>/${CMAKE_INSTALL_LIBDIR}, found relative to the module.
file(RELATIVE_PATH covnav_python_to_lib
  /prefix/${COVNAV_PYTHON_INSTALL_DIR}/covnav /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(covnav_python PROPERTIES INSTALL_RPATH "$ORIGIN/${covnav_python_to_lib}")
install(TARGETS covnav_python LIBRARY DESTINATION ${COVNAV_PYTHON_INSTALL_DIR}/covnav)
install(FILES ${covnav_python_sources} DESTINATION ${COVNAV_PYTHON_INSTALL_DIR}/covnav)
