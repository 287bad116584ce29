# parkbot_set_warnings(<target>): the project's warning set on one target.
# Warnings are per target (never global) so third-party code is not affected.
function(parkbot_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wpedantic)
  if(PARKBOT_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
