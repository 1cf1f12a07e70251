# Schema files under keywords/ must follow keywords/README.md (the script runs through its shebang).
add_test(NAME keyword_files COMMAND ${CMAKE_SOURCE_DIR}/tools/lint/check_keyword_files.py ${CMAKE_SOURCE_DIR}/keywords)
set_tests_properties(keyword_files PROPERTIES LABELS lint)

# Every include in src/<module>/ respects the dependency table of docs/architecture.md.
add_test(NAME layering COMMAND ${CMAKE_SOURCE_DIR}/tools/lint/check_layering.py ${CMAKE_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS lint)
