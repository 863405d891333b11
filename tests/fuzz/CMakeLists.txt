# SPDX-License-Identifier: MIT
# The deck-reader fuzzer (configure with CC=clang -DFSI_FUZZ=ON; scripts/test.sh does). The test
# fuzz_deck runs a fixed number of inputs (fixed seed) from a seed corpus of every deck in cases/ and
# tests/bad_decks/ (label `fuzz`); new inputs it finds go to build-fuzz/tests/fuzz/corpus.
add_executable(fuzz_deck fuzz_deck.c)
target_link_libraries(fuzz_deck PRIVATE fsi_app)
target_link_options(fuzz_deck PRIVATE -fsanitize=fuzzer)
set(FSI_FUZZ_RUNS 20000 CACHE STRING "inputs the fuzz_deck test runs (~280/s here)")
add_test(NAME fuzz_deck
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_deck>
                 ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${FSI_FUZZ_RUNS})
set_tests_properties(fuzz_deck PROPERTIES LABELS fuzz TIMEOUT 900)
