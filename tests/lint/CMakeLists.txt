# Schema files under keywords/ must follow keywords/README.md (the script runs through its shebang).
add_test(NAME keyword_files COMMAND ${CMAKE_SOURCE_DIR}/tools/lint/check_keyword_files.py ${CMAKE_SOURCE_DIR}/keywords)
set_tests_properties(keyword_files PROPERTIES LABELS lint)
