# VIEWPLAN_GLUE_O0 (issue 37; the sanitizer tree of scripts/test-all.sh): the programs are
# compiled at -O0, the science libraries (common/, imaging/) and the transport as the build
# type says. Under the sanitizers a program's compile time is mostly CLI11's and DDS's
# headers (CLI11's alone: 11 s a file at -O1), and its run time in the tests mostly the
# libraries'. With every program and test at -O0 the tree built in 498 s instead of 736 s,
# its tests taking 305 s instead of 252 s, most of that the science's own tests (e.g.
# core_block_posterior 5.8 -> 25.9 s): those stay at -O1 here. The sanitizers instrument
# both alike.
#
# viewplan_glue_optimization(): the targets a folder defines after this call are programs
# (services/, tools/, bench/, tests/ after the science's own tests).
macro(viewplan_glue_optimization)
  if(VIEWPLAN_GLUE_O0)
    add_compile_options(-O0)  # after the build type's -O in the command line, so it wins
  endif()
endmacro()
