# Fuzzed parsers. Each harness defines LLVMFuzzerTestOneInput. In every build it is linked
# with replay_main.cpp and ctest replays its committed corpus (fuzz.<parser>, seconds). With
# -DTETHER_FUZZ=ON under clang, it is also linked with libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer as build-fuzz/bin/tether-fuzz-<parser> (docs/testing.md#fuzzing).
set(tether_fuzz_parsers deployment soak_spec rtt_trace expression fault_list)
foreach(parser ${tether_fuzz_parsers})
  add_executable(tether-fuzz-${parser}-replay fuzz_${parser}.cpp replay_main.cpp)
  target_link_libraries(tether-fuzz-${parser}-replay PRIVATE tether_components tether_runtime
                        tether_soak tether_model)
  target_include_directories(tether-fuzz-${parser}-replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(tether-fuzz-${parser}-replay PRIVATE
                             TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME fuzz.${parser}
           COMMAND tether-fuzz-${parser}-replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${parser})
  set_tests_properties(fuzz.${parser} PROPERTIES TIMEOUT 120
                       WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${parser})
  if(TETHER_FUZZ)
    add_executable(tether-fuzz-${parser} fuzz_${parser}.cpp)
    target_link_libraries(tether-fuzz-${parser} PRIVATE tether_components tether_runtime
                          tether_soak tether_model)
    target_include_directories(tether-fuzz-${parser} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(tether-fuzz-${parser} PRIVATE
                               TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(tether-fuzz-${parser} PRIVATE -fsanitize=fuzzer,address,undefined)
  endif()
endforeach()
