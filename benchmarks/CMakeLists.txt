# Benchmarks are built by CI so they keep compiling; they are run by hand (docs/benchmarks.md).
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${_bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE pcaprm::core pcaprm_warnings)
endforeach()
