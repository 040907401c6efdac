# Same seed, same plan: `hbf plan --out` twice on the default scene gives the same actions (the
# statistics and times may differ; the actions, with every waypoint, may not).
foreach(i 1 2)
  execute_process(COMMAND ${HBF} plan scenes/examples/push_cabinet.json --seed 7 --out ${OUTDIR}/det-${i}.json
                  WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err TIMEOUT 60)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "hbf plan exited ${code}: ${err}")
  endif()
  file(READ ${OUTDIR}/det-${i}.json text)
  string(JSON actions${i} GET "${text}" actions)
  string(JSON length${i} LENGTH "${text}" actions)
endforeach()
if(length1 EQUAL 0)
  message(FATAL_ERROR "no actions in the plan")
endif()
if(NOT actions1 STREQUAL actions2)
  message(FATAL_ERROR "seed 7 gave two different plans:\n${actions1}\n---\n${actions2}")
endif()
