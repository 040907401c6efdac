# Properties over seeds (docs/decisions/0060-test-seeds.md): `hbf plan ${SCENE} --seed S --json
# --out` for every S in ${SEEDS} (a ;-list), each bounded by ${MAX_ITER} expansions. At least
# ${MIN_SOLVED} of them solve; every plan found passes hbf plan's validators ("valid":true), has
# ${MIN_LENGTH} to ${MAX_LENGTH} actions, and its plan file passes `hbf validate --plan` (the
# independent re-check of the file); an unsolved run ends with exit 1, never another code.
cmake_policy(SET CMP0054 NEW)  # "solved" in if() is a string, not a variable
file(MAKE_DIRECTORY ${OUTDIR})
set(count_solved 0)
set(lengths "")
foreach(seed ${SEEDS})
  set(out ${OUTDIR}/plan-${seed}.json)
  file(REMOVE ${out})
  execute_process(COMMAND ${HBF} plan ${SCENE} --seed ${seed} --max-iterations ${MAX_ITER}
                          --timeout 120 --json --out ${out}
                  WORKING_DIRECTORY ${WORKDIR}
                  RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT code MATCHES "^[01]$")
    message(FATAL_ERROR "seed ${seed}: hbf plan exited ${code}\n${stdout}\n${stderr}")
  endif()
  string(JSON status GET "${stdout}" status)
  if(NOT status STREQUAL "solved")
    if(NOT code EQUAL 1)
      message(FATAL_ERROR "seed ${seed}: ${status} but exit ${code}")
    endif()
    list(APPEND lengths "-")
    continue()
  endif()
  string(JSON valid GET "${stdout}" valid)
  string(JSON length GET "${stdout}" length)
  if(NOT code EQUAL 0 OR NOT valid)
    message(FATAL_ERROR "seed ${seed}: solved, but exit ${code} and valid ${valid}\n${stdout}\n${stderr}")
  endif()
  if(length LESS MIN_LENGTH OR length GREATER MAX_LENGTH)
    message(FATAL_ERROR "seed ${seed}: ${length} actions, outside [${MIN_LENGTH}, ${MAX_LENGTH}]\n${stdout}")
  endif()
  execute_process(COMMAND ${HBF} validate ${SCENE} --plan ${out}
                  WORKING_DIRECTORY ${WORKDIR}
                  RESULT_VARIABLE vcode OUTPUT_VARIABLE vout ERROR_VARIABLE verr)
  if(NOT vcode EQUAL 0 OR NOT vout MATCHES ": valid plan for .*: ${length} actions re-validated")
    message(FATAL_ERROR "seed ${seed}: hbf validate --plan exited ${vcode}\n${vout}\n${verr}")
  endif()
  math(EXPR count_solved "${count_solved} + 1")
  list(APPEND lengths ${length})
endforeach()
list(LENGTH SEEDS count)
message(STATUS "${SCENE}: ${count_solved} of ${count} seeds solved, lengths ${lengths}")
if(count_solved LESS MIN_SOLVED)
  message(FATAL_ERROR "${SCENE}: ${count_solved} of ${count} seeds solved, fewer than ${MIN_SOLVED}")
endif()
