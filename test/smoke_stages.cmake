# Runs configs/smoke_stages.json (two stages) through sgsoft_train: each stage writes its model, the
# second starts from the first, and a rerun skips both.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${MAKE} ${WORK}/data 5 400 RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "make_tiny_benchmark failed")
endif()
set(train_command ${TRAIN} ${CONFIG} --data ${WORK}/data --out ${WORK}/out --cache ${WORK}/cache)
execute_process(COMMAND ${train_command} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(rc)
  message(FATAL_ERROR "sgsoft_train failed: ${err}")
endif()
foreach(file out/checkpoints/stage1.sgsoft out/checkpoints/stage1/finished out/model.sgsoft out/checkpoints/stage2/finished)
  if(NOT EXISTS ${WORK}/${file})
    message(FATAL_ERROR "sgsoft_train did not write ${file}")
  endif()
endforeach()
if(NOT err MATCHES "starting from ${WORK}/out/checkpoints/stage1.sgsoft")
  message(FATAL_ERROR "the second stage did not start from the first stage's model: ${err}")
endif()
execute_process(COMMAND ${train_command} RESULT_VARIABLE rc OUTPUT_VARIABLE again)
if(rc OR NOT again MATCHES "parts first \\(1/2\\): finished before" OR NOT again MATCHES "lower rate \\(2/2\\): finished before")
  message(FATAL_ERROR "a rerun did not skip the finished stages: ${again}")
endif()

# A stage appended to the finished curriculum trains alone, from the model the last stage wrote
# (the curriculum's output then, which the stage before it now needs as its own file).
file(READ ${CONFIG} json)
string(JSON stage_count LENGTH "${json}" stages)
string(JSON json SET "${json}" stages ${stage_count}
       "{\"name\": \"appended\", \"steps\": 5, \"lr\": 0.0005, \"warmup_steps\": 0, \"part_only_steps\": 0, \"blend_steps\": 0}")
file(WRITE ${WORK}/appended.json "${json}")
execute_process(COMMAND ${TRAIN} ${WORK}/appended.json --data ${WORK}/data --out ${WORK}/out --cache ${WORK}/cache
                RESULT_VARIABLE rc OUTPUT_VARIABLE appended ERROR_VARIABLE err)
if(rc OR NOT appended MATCHES "copied to ${WORK}/out/checkpoints/stage2.sgsoft"
   OR NOT err MATCHES "starting from ${WORK}/out/checkpoints/stage2.sgsoft")
  message(FATAL_ERROR "an appended stage did not start from the finished curriculum's model: ${appended} ${err}")
endif()
if(NOT EXISTS ${WORK}/out/checkpoints/stage3/finished)
  message(FATAL_ERROR "the appended stage did not finish: ${appended}")
endif()
