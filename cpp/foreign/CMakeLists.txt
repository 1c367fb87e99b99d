# The SWI-Prolog foreign library: a thin layer from Prolog terms to core calls.
file(GLOB PLOCRL_FOREIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(PLOCRL_FOREIGN_SOURCES)
  add_library(plocrl_foreign MODULE ${PLOCRL_FOREIGN_SOURCES})
  plocrl_target_defaults(plocrl_foreign)
  set_target_properties(plocrl_foreign PROPERTIES
    PREFIX "" OUTPUT_NAME plocrl4pl
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  target_link_libraries(plocrl_foreign PRIVATE plocrl_core PkgConfig::SWIPL Threads::Threads)
  # SWI-cpp2.h's A1, A2... macros clash with names in Eigen and OpenCV: use PL_A1...
  target_compile_definitions(plocrl_foreign PRIVATE PL_SAFE_ARG_MACROS)
endif()

# The disk cache's files and the curved summary in them, read as the
# foreign library reads them (these sources use no SWI-Prolog), compiled
# into a target of its own: the C++ tests, bench fuzz.
function(plocrl_add_cache_reader target)
  set(dir ${PROJECT_SOURCE_DIR}/cpp/foreign)
  target_sources(${target} PRIVATE
    ${dir}/disk_cache.cpp
    ${dir}/curved_summary.cpp
    ${dir}/content_hash.cpp
    ${dir}/scene_spec.cpp
    ${dir}/scene_data.cpp)
  target_include_directories(${target} PRIVATE ${dir})
  target_link_libraries(${target} PRIVATE ${CMAKE_DL_LIBS})
endfunction()
