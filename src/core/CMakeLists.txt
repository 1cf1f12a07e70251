add_library(pontoon_core STATIC
  diagnostics.cpp
)
target_include_directories(pontoon_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(pontoon_core PUBLIC Eigen3::Eigen fmt::fmt)
pontoon_set_warnings(pontoon_core)
