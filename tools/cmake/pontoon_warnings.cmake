# Warning flags applied to every Pontoon target through pontoon_set_warnings().
function(pontoon_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local -Wno-unused-parameter)
endfunction()
