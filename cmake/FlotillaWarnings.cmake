# Per-target warning flags: call flotilla_warnings(target) on every target we own.
function(flotilla_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
                                           -Wdouble-promotion -Wformat=2)
  if(FLOTILLA_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
