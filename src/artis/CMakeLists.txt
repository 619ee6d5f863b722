# Modules in dependency order (see README "Architecture"). Each module is a
# static library artis_<module> (alias artis::<module>); artis::artis is the
# umbrella that links them all.
set(ARTIS_MODULES util io synth features deep hands similarity tracking matching eval vis online pipeline)
set(ARTIS_PRESENT_MODULES "")
foreach(module ${ARTIS_MODULES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
    list(APPEND ARTIS_PRESENT_MODULES ${module})
  endif()
endforeach()
set(ARTIS_PRESENT_MODULES ${ARTIS_PRESENT_MODULES} PARENT_SCOPE)

add_library(artis INTERFACE)
add_library(artis::artis ALIAS artis)
foreach(module ${ARTIS_PRESENT_MODULES})
  target_link_libraries(artis INTERFACE artis::${module})
endforeach()
if(ARTIS_INSTALL)
  install(TARGETS artis EXPORT artisTargets)
endif()
