# hbf_set_warnings(target): the warning set every first-party target builds with.
function(hbf_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
endfunction()
