# Runs `evtol mesh --preset paper` and checks each domain's cells against the paper's Table 2
# within 25 %: outer 371128, middle 318014, body 1544660, each propeller 120194.
#   cmake -DEVTOL=<evtol> -DJSON_CHECK=<evtol_json_check> -DOUT=<dir> -P check_paper_counts.cmake
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND ${EVTOL} mesh --preset paper --aero blades --out ${OUT} RESULT_VARIABLE code
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "evtol mesh --preset paper exited ${code}\n${out}${err}")
endif()
# Each count within 25 % of Table 2's, read by evtol_json_check (which says each count it read).
set(table2_outer 371128)
set(table2_middle 318014)
set(table2_body 1544660)
foreach(k 1 2 3 4 5 6 7 8)
  set(table2_prop${k} 120194)
endforeach()
set(checks)
foreach(domain outer middle body prop1 prop2 prop3 prop4 prop5 prop6 prop7 prop8)
  math(EXPR lo "${table2_${domain}} * 75 / 100")
  math(EXPR hi "${table2_${domain}} * 125 / 100")
  list(APPEND checks "cells/${domain}>=${lo}" "cells/${domain}<=${hi}")
endforeach()
# The smallest cell is only reported (paper: 0.001 L): any size passes.
list(APPEND checks "smallest_cell_L>=0")
execute_process(COMMAND ${JSON_CHECK} ${OUT}/mesh_report.json ${checks} RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${OUT}/mesh_report.json: the cells are not those of Table 2 (allowed 75 % .. 125 %)")
endif()
