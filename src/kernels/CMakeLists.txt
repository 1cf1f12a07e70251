# Header-only pointwise physics: materials, EOS, element operators, SPH kernels.
add_library(pontoon_kernels INTERFACE)
target_link_libraries(pontoon_kernels INTERFACE pontoon_core)
