add_library(pontoon_fem STATIC
  solid_groups.cpp
  solid_stage.cpp
  boundary_stages.cpp
)
target_link_libraries(pontoon_fem PUBLIC pontoon_core pontoon_state PRIVATE pontoon_kernels pontoon_model OpenMP::OpenMP_CXX)
pontoon_set_warnings(pontoon_fem)
