# `andi report --only trace` on a tree with a trace defect: exit 1, and the dossier written all the
# same, its verdict at the top naming findings and its trace piece the defect (req~andi-report~1),
# the pieces left out named under the verdict (dsn~report-only~1).
#   -DANDI=path/to/andi -DROOT=tree with a defect -DOUT=scratch folder
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${ANDI} report --only trace --root ${ROOT} --out-dir ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "expected exit 1 (findings), got ${rc}:\n${out}${err}")
endif()
if(NOT out MATCHES "trace: [^\n]* [1-9][0-9]* defect" OR NOT out MATCHES "report: [^\n]*findings"
   OR NOT out MATCHES "claims: not computed \\(--only\\)")
  message(FATAL_ERROR "the summary does not name the trace defect and the findings:\n${out}${err}")
endif()
file(READ ${OUT}/index.html page)
string(FIND "${page}" "<p class=\"findings\" id=\"verdict\">Findings:" verdict)
string(FIND "${page}" "<h2 id=\"trace\">" first_piece)
string(FIND "${page}" "<p id=\"left-out\">Not computed (andi report --only): claims, bounds, golden, figures, conformance, coverage, robustness.</p>" left_out)
if(verdict LESS 0 OR NOT verdict LESS first_piece OR left_out LESS verdict OR NOT left_out LESS first_piece)
  message(FATAL_ERROR "index.html does not say at the top that there are findings:\n${page}")
endif()
if(NOT page MATCHES "dangling-tag: " OR NOT EXISTS ${OUT}/trace/trace-matrix.md)
  message(FATAL_ERROR "the dossier does not show the defect or lacks the matrix:\n${page}")
endif()
message(STATUS "exit 1 and the dossier says so:\n${out}")
