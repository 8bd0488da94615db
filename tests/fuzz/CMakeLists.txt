# libFuzzer targets for the mesh readers (configure with clang++ and SYMMAT_BUILD_FUZZERS=ON;
# scripts/fuzz_readers.sh does it). Each target links a copy of the reader sources built with
# the fuzzer, address and undefined-behaviour sanitizers, so the fuzzers build without the rest
# of the library.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SYMMAT_BUILD_FUZZERS needs clang (libFuzzer); set CMAKE_CXX_COMPILER=clang++")
endif()

set(SYMMAT_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g -O1)
set(SYMMAT_SOURCE_DIR ${PROJECT_SOURCE_DIR}/symmat)

add_library(symmat_fuzz_readers STATIC
  ${SYMMAT_SOURCE_DIR}/io/base64.cc
  ${SYMMAT_SOURCE_DIR}/io/read_file.cc
  ${SYMMAT_SOURCE_DIR}/io/read_gmsh.cc
  ${SYMMAT_SOURCE_DIR}/io/read_medit.cc
  ${SYMMAT_SOURCE_DIR}/io/read_tetgen.cc
  ${SYMMAT_SOURCE_DIR}/io/read_vtu.cc
  ${SYMMAT_SOURCE_DIR}/io/text_scanner.cc
  ${SYMMAT_SOURCE_DIR}/io/xml_text.cc
  ${SYMMAT_SOURCE_DIR}/mesh/validate_mesh.cc)
target_include_directories(symmat_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(symmat_fuzz_readers PUBLIC Eigen3::Eigen)
target_compile_options(symmat_fuzz_readers PUBLIC ${SYMMAT_FUZZ_FLAGS})
target_link_options(symmat_fuzz_readers PUBLIC -fsanitize=address,undefined)

foreach(reader gmsh tetgen medit vtu)
  add_executable(fuzz_${reader} fuzz_${reader}.cc)
  target_link_libraries(fuzz_${reader} PRIVATE symmat_fuzz_readers)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
