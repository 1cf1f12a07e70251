# Table-driven tests over every keyword layout in keywords/: defaults, sentinel values and
# fixed / long / free round trips through the generic reader and writer.
add_executable(test_keywords_all test_keywords_all.cpp test_directives.cpp test_writer_marker.cpp)
target_link_libraries(test_keywords_all PRIVATE pontoon_keyword GTest::gtest GTest::gtest_main)
target_compile_definitions(test_keywords_all PRIVATE PONTOON_KEYWORD_DIR="${CMAKE_SOURCE_DIR}/keywords")
pontoon_set_warnings(test_keywords_all)
gtest_discover_tests(test_keywords_all PROPERTIES LABELS "keyword")
