# Benchmarks print figures and ratios against a baseline run in the same
# process; they never pass or fail on time. Every bench/bench_*.cpp is one
# executable in build/bin, linked with the core and PCL (the baselines use
# PCL's normals and plane segmentation).
find_package(PCL REQUIRED COMPONENTS common io features segmentation)
file(GLOB PLOCRL_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${PLOCRL_BENCHES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  plocrl_target_defaults(${name})
  target_link_libraries(${name} PRIVATE plocrl_core ${PCL_LIBRARIES})
  target_include_directories(${name} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(${name} PRIVATE ${PCL_DEFINITIONS}
    PLOCRL_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()

# bench fuzz reads disk cache files as the foreign library does.
plocrl_add_cache_reader(bench_fuzz)

# bench curved takes a scene's options as the foreign library does.
target_sources(bench_curved PRIVATE ${PROJECT_SOURCE_DIR}/cpp/foreign/scene_spec.cpp)
target_include_directories(bench_curved PRIVATE ${PROJECT_SOURCE_DIR}/cpp/foreign)
target_sources(bench_curved_kinds PRIVATE ${PROJECT_SOURCE_DIR}/cpp/foreign/scene_spec.cpp)
target_include_directories(bench_curved_kinds PRIVATE ${PROJECT_SOURCE_DIR}/cpp/foreign)
