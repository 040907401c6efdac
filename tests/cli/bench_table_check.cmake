# scripts/bench-table on a committed `hbf bench --json` fixture: the printed table must be exactly
# the expected one, --update must replace only the marked region of a Markdown file, and a file
# without the markers must be refused with exit 2. Keeps the script that makes docs/benchmarks.md's
# table from rotting.
set(fixture tests/data/bench/bench-table-fixture.json)
set(md ${OUTDIR}/bench-table-update.md)

# bench_table(<args...>): runs the script; sets code, out and err.
function(bench_table)
  execute_process(COMMAND ${WORKDIR}/scripts/bench-table ${ARGN} WORKING_DIRECTORY ${WORKDIR}
                  RESULT_VARIABLE c OUTPUT_VARIABLE o ERROR_VARIABLE e TIMEOUT 60)
  set(code "${c}" PARENT_SCOPE)
  set(out "${o}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
endfunction()

bench_table(${fixture})
file(READ ${WORKDIR}/tests/data/bench/bench-table-expected.md expected)
if(NOT code EQUAL 0 OR NOT out STREQUAL expected)
  message(FATAL_ERROR "bench-table exited ${code} and printed\n${out}\nexpected\n${expected}\n${err}")
endif()

file(WRITE ${md} "# Title\n\nbefore\n<!-- bench-table:begin -->\nold table\n<!-- bench-table:end -->\nafter\n")
bench_table(--update ${md} ${fixture})
file(READ ${md} updated)
set(want "# Title\n\nbefore\n<!-- bench-table:begin -->\n${expected}<!-- bench-table:end -->\nafter\n")
if(NOT code EQUAL 0 OR NOT out STREQUAL "" OR NOT updated STREQUAL want)
  message(FATAL_ERROR "--update exited ${code}, printed '${out}', wrote\n${updated}\nexpected\n${want}\n${err}")
endif()

file(WRITE ${md} "no markers here\n")
bench_table(--update ${md} ${fixture})
file(READ ${md} untouched)
if(NOT code EQUAL 2 OR NOT err MATCHES "bench-table-update\\.md: expected one line"
   OR NOT untouched STREQUAL "no markers here\n")
  message(FATAL_ERROR "a file without markers: exit ${code}, stderr '${err}', file now '${untouched}'")
endif()
