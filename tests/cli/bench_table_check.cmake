# scripts/bench-table on a committed `hbf bench --json` fixture: the printed table must be exactly
# the expected one, --update must replace only the marked region of a Markdown file, and a file
# without the markers must be refused with exit 2. Keeps the script that makes docs/benchmarks.md's
# table from rotting.
set(script ${WORKDIR}/scripts/bench-table)
set(fixture tests/data/bench/bench-table-fixture.json)
execute_process(COMMAND ${script} ${fixture} WORKING_DIRECTORY ${WORKDIR}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "bench-table exited ${code}:\n${err}")
endif()
file(READ ${WORKDIR}/tests/data/bench/bench-table-expected.md expected)
if(NOT out STREQUAL expected)
  message(FATAL_ERROR "bench-table printed\n${out}\nexpected\n${expected}")
endif()

set(md ${OUTDIR}/bench-table-update.md)
file(WRITE ${md} "# Title\n\nbefore\n<!-- bench-table:begin -->\nold table\n<!-- bench-table:end -->\nafter\n")
execute_process(COMMAND ${script} --update ${md} ${fixture} WORKING_DIRECTORY ${WORKDIR}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT code EQUAL 0 OR NOT out STREQUAL "")
  message(FATAL_ERROR "bench-table --update exited ${code}, printed '${out}':\n${err}")
endif()
file(READ ${md} updated)
set(want "# Title\n\nbefore\n<!-- bench-table:begin -->\n${expected}<!-- bench-table:end -->\nafter\n")
if(NOT updated STREQUAL want)
  message(FATAL_ERROR "--update wrote\n${updated}\nexpected\n${want}")
endif()

file(WRITE ${md} "no markers here\n")
execute_process(COMMAND ${script} --update ${md} ${fixture} WORKING_DIRECTORY ${WORKDIR}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT code EQUAL 2 OR NOT err MATCHES "bench-table-update\\.md: expected one line")
  message(FATAL_ERROR "a file without markers: exit ${code}, stderr '${err}' (expected exit 2)")
endif()
file(READ ${md} untouched)
if(NOT untouched STREQUAL "no markers here\n")
  message(FATAL_ERROR "a refused --update changed the file: ${untouched}")
endif()
