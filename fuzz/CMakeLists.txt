# libFuzzer harnesses of what reads hostile files: the .vif reader, the point-file readers, the mesh
# reader feeding the oracle, and a read model evaluated by the functor. One harness per file; each
# links libFuzzer's main, AddressSanitizer and UndefinedBehaviorSanitizer. `./run fuzz [SECONDS]`
# builds and runs them on their seed corpora (fuzz/corpus/<harness>/).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VARIMP_BUILD_FUZZERS needs clang (libFuzzer); configure with CXX=clang++ "
                      "(this compiler is ${CMAKE_CXX_COMPILER_ID})")
endif()

# Sanitizer reports abort (no recovery), so that libFuzzer keeps the input as a crash.
set(VARIMP_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

function(varimp_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Variational_implicit_3)
  # point_file.h is the tool's reader of .xyz/.xyzv files
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src/varimp)
  target_compile_options(${name} PRIVATE ${VARIMP_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${VARIMP_FUZZ_FLAGS})
endfunction()

varimp_fuzzer(fuzz_vif)
varimp_fuzzer(fuzz_points)
varimp_fuzzer(fuzz_mesh)
varimp_fuzzer(fuzz_model)

# One target for all, so that `cmake --build --target varimp_fuzzers -j N` compiles them in parallel.
add_custom_target(varimp_fuzzers DEPENDS fuzz_vif fuzz_points fuzz_mesh fuzz_model)
