# Warnings are errors for our own targets; third-party headers come in as SYSTEM includes.
function(hoverlab_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Werror)
  if(HOVERLAB_SANITIZE)
    # -O1 keeps the sanitized unit tests a few times faster than -O0, with asserts still on (Debug).
    # GCC's -Wmaybe-uninitialized is unreliable under the sanitizers' instrumentation (it fires in
    # libstdc++'s <regex>); the release build keeps the warning.
    target_compile_options(${target} PRIVATE -O1 -Wno-maybe-uninitialized -fsanitize=address,undefined -fno-omit-frame-pointer
                           -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
