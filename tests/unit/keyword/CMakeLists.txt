# Unit tests of the keyword reader: lexer, predicates, expressions, schemas, reader and writer.
add_executable(test_keyword
  test_lexer.cpp
  test_predicate.cpp
  test_schema.cpp
  test_reader.cpp
  test_writer.cpp
  test_builtin.cpp
  test_files.cpp
)
target_link_libraries(test_keyword PRIVATE pontoon_keyword GTest::gtest GTest::gtest_main)
target_compile_definitions(test_keyword PRIVATE PONTOON_KEYWORD_DIR="${PONTOON_KEYWORD_DIR}")
pontoon_set_warnings(test_keyword)
gtest_discover_tests(test_keyword PROPERTIES LABELS "keyword")
