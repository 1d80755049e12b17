# sgsoft_view renders a headless screenshot under Xvfb, and the picture is a real render:
# not blank, both shapes visible (check_screenshot looks at the two halves).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND xvfb-run -a ${VIEW} ${DATA}/human_a.off ${DATA}/human_b.off --screenshot ${WORK}/view.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(rc)
  message(FATAL_ERROR "sgsoft_view --screenshot failed")
endif()
execute_process(COMMAND ${CHECK} ${WORK}/view.png 2 RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(rc)
  message(FATAL_ERROR "the screenshot is not a real render of both shapes")
endif()
# A white image must fail the same check (the check can fail).
execute_process(COMMAND ${CHECK} ${BLANK} 2 RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc)
  message(FATAL_ERROR "check_screenshot accepted a blank image")
endif()
