# Generic LS-DYNA keyword reader: XML schemas, predicates, reader and writer.
add_library(pontoon_keyword STATIC
  schema.cpp
  predicate.cpp
  expression.cpp
  lexer.cpp
  limits.cpp
  transform.cpp
  record.cpp
  reader.cpp
  writer.cpp
)
target_include_directories(pontoon_keyword PUBLIC ${PROJECT_SOURCE_DIR}/src)
if(TARGET pugixml::pugixml)
  set(_pontoon_pugixml pugixml::pugixml)
else()
  set(_pontoon_pugixml pugixml)
endif()
target_link_libraries(pontoon_keyword PUBLIC pontoon_core ${_pontoon_pugixml} fmt::fmt)
target_compile_definitions(pontoon_keyword PRIVATE PONTOON_KEYWORD_DIR="${PONTOON_KEYWORD_DIR}")
pontoon_set_warnings(pontoon_keyword)
