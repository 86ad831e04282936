# evtol_warnings(target): the project's warning set, applied to its own targets only.
function(evtol_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()
