# The Python module artis._artis: one bind_<module>.cc per library module,
# called in layer order from main.cc. Built into ${PROJECT_BINARY_DIR}/python/artis
# next to copies of the pure-Python files, so that adding
# ${PROJECT_BINARY_DIR}/python to sys.path (set-up does this with a .pth file)
# makes `import artis` work.
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(bind_sources main.cc)
set(bind_defs "")
foreach(module ${ARTIS_PRESENT_MODULES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/bind_${module}.cc)
    list(APPEND bind_sources src/bind_${module}.cc)
    string(TOUPPER ${module} upper)
    list(APPEND bind_defs ARTIS_BIND_${upper})
  endif()
endforeach()
# The options classes (options_class.h) of every module's options structs.
if(online IN_LIST ARTIS_PRESENT_MODULES)
  list(APPEND bind_sources src/bind_options.cc)
  list(APPEND bind_defs ARTIS_BIND_OPTIONS)
endif()
list(TRANSFORM bind_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/ REGEX "^main.cc$")

pybind11_add_module(_artis NO_EXTRAS ${bind_sources})
target_include_directories(_artis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(_artis PRIVATE artis::artis)
target_compile_definitions(_artis PRIVATE VERSION_INFO="${PROJECT_VERSION}" ${bind_defs})
artis_set_warnings(_artis)
set(ARTIS_PY_OUT ${PROJECT_BINARY_DIR}/python/artis)
set_target_properties(_artis PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARTIS_PY_OUT})

file(GLOB ARTIS_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/artis/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/artis/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/artis/py.typed)
set(copied "")
foreach(f ${ARTIS_PY_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${ARTIS_PY_OUT}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${ARTIS_PY_OUT}/${name}
                     DEPENDS ${f})
  list(APPEND copied ${ARTIS_PY_OUT}/${name})
endforeach()
add_custom_target(artis_python_files ALL DEPENDS ${copied})
add_dependencies(_artis artis_python_files)

if(SKBUILD)
  install(TARGETS _artis LIBRARY DESTINATION artis)
  install(FILES ${ARTIS_PY_FILES} DESTINATION artis)
endif()
