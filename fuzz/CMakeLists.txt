# libFuzzer targets for the mesh readers (ORB_FUZZ=ON, clang only; run them with scripts/fuzz.sh).
# The readers, the report and EdgeTopology are compiled again here with coverage instrumentation
# and ASan + UBSan, independently of the rest of orb_core.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ORB_FUZZ=ON needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ (see scripts/fuzz.sh)")
endif()

set(ORB_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

add_library(orb_fuzz_io STATIC
  ${PROJECT_SOURCE_DIR}/core/src/io_common.cpp
  ${PROJECT_SOURCE_DIR}/core/src/io_obj.cpp
  ${PROJECT_SOURCE_DIR}/core/src/io_off.cpp
  ${PROJECT_SOURCE_DIR}/core/src/io_ply.cpp
  ${PROJECT_SOURCE_DIR}/core/src/report.cpp
  ${PROJECT_SOURCE_DIR}/core/src/mesh.cpp
  ${PROJECT_SOURCE_DIR}/core/src/errors.cpp)
target_include_directories(orb_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(orb_fuzz_io PUBLIC Eigen3::Eigen)
target_compile_options(orb_fuzz_io PRIVATE -fsanitize=fuzzer-no-link ${ORB_FUZZ_SANITIZERS})

foreach(fmt obj off ply)
  add_executable(fuzz_${fmt} fuzz_${fmt}.cpp)
  target_link_libraries(fuzz_${fmt} PRIVATE orb_fuzz_io)
  target_compile_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer ${ORB_FUZZ_SANITIZERS})
  target_link_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
