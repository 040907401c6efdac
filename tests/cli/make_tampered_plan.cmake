# Copies the plan IN to OUT with a waypoint put before the first of the first motion (the robot
# does not start there): a well-formed plan for the right scene that the independent validator
# must refuse at step 1. The pusher has two joints.
file(READ ${IN} text)
string(FIND "${text}" "\"path\": [" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${IN}: no motion path to tamper with")
endif()
math(EXPR at "${at} + 9")
string(SUBSTRING "${text}" 0 ${at} head)
string(SUBSTRING "${text}" ${at} -1 rest)
string(FIND "${rest}" "[" inner)
math(EXPR inner "${inner} + 1")
string(SUBSTRING "${rest}" 0 ${inner} mid)
string(SUBSTRING "${rest}" ${inner} -1 rest)
file(WRITE ${OUT} "${head}${mid}0.05, 0.0], [${rest}")
