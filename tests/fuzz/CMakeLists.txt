# Fuzz targets (dsn~fuzz-targets~1). Each is one file fuzz_<name>.cpp defining
# LLVMFuzzerTestOneInput, with a seed corpus in corpus/<name>/ and, in regressions/<name>/,
# every input that once crashed it.
#  - with the tests (ANDI_BUILD_TESTS): andi_fuzz_<name>_replay runs the corpus and the
#    regressions once through the target (ctest "fuzz replay: <name>"), so they are regression
#    tests of the suite, the sanitizer build included;
#  - ANDI_FUZZ=ON (clang, preset asan): andi_fuzz_<name> is a libFuzzer binary with ASan and
#    UBSan, built in the same tree as the sanitizer tests; .ci/run and the README run it
#    (tests/fuzz/run.sh).
# To add a target: write fuzz_<name>.cpp, put a few valid inputs in corpus/<name>/, and add
# <name> to this list.
set(andi_fuzz_targets csv eval tolerances)

foreach(name ${andi_fuzz_targets})
  if(ANDI_FUZZ)
    add_executable(andi_fuzz_${name} fuzz_${name}.cpp)
    target_compile_options(andi_fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(andi_fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(andi_fuzz_${name} PRIVATE andi::lib andi_warnings)
  endif()
  if(ANDI_BUILD_TESTS)
    add_executable(andi_fuzz_${name}_replay fuzz_${name}.cpp replay_main.cpp)
    target_link_libraries(andi_fuzz_${name}_replay PRIVATE andi::lib andi_test_build andi_warnings)
    file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*
                                       ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
    list(SORT inputs)
    # [itest->dsn~fuzz-targets~1]
    add_test(NAME "fuzz replay: ${name}" COMMAND andi_fuzz_${name}_replay ${inputs})
  endif()
endforeach()
