# viewplan_set_warnings(<target>): the warning set for viewplan's own code. Generated type
# support is compiled without it (see ViewplanIdl.cmake), as code we do not write.
function(viewplan_set_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion
      -Wnon-virtual-dtor -Woverloaded-virtual>
    $<$<BOOL:${VIEWPLAN_WERROR}>:-Werror>)
endfunction()
