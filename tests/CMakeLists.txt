# C++ tests: one doctest binary; every TEST_CASE is its own CTest test.
include(doctest)
file(GLOB PLOCRL_CPP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/*.cpp)
add_executable(plocrl_cpp_tests ${PLOCRL_CPP_TESTS})
plocrl_target_defaults(plocrl_cpp_tests)
target_link_libraries(plocrl_cpp_tests PRIVATE plocrl_core aleph_core doctest::doctest)
target_compile_definitions(plocrl_cpp_tests PRIVATE
  PLOCRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PLOCRL_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  PLOCRL_SEGMENT_TOOL="${CMAKE_BINARY_DIR}/bin/plocrl-segment")
# The disk cache's files and the curved summary in them, as the foreign
# library writes and reads them (cpp/foreign/CMakeLists.txt).
plocrl_add_cache_reader(plocrl_cpp_tests)
# The scene cache and the grid it gives the curved summary (no SWI-Prolog
# either): a scene kept in memory against its frame loaded again.
target_sources(plocrl_cpp_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/cpp/foreign/scene_cache.cpp
  ${PROJECT_SOURCE_DIR}/cpp/foreign/scene_grid.cpp)
add_dependencies(plocrl_cpp_tests plocrl-segment)  # the end-to-end tool tests run it
doctest_discover_tests(plocrl_cpp_tests TEST_PREFIX "cpp/" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Prolog tests: every tests/prolog/test_*.pl is one plunit run.
file(GLOB PLOCRL_PL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/prolog/test_*.pl)
foreach(file ${PLOCRL_PL_TESTS})
  get_filename_component(name ${file} NAME_WE)
  plocrl_prolog_test(${name} ${file})
endforeach()
