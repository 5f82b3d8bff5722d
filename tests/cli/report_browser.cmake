# The browser check of `andi report` (dsn~report-browser-check~1): a fresh dossier of the source
# tree (a copy of DOSSIER, which the test "andi report twice" writes) must pass tests/cli/report_page_check.cmake, and two broken copies must fail it: one with a
# link target removed, one with a figure replaced by
# text (the link resolves, the image does not decode).
#   -DDOSSIER=folder -DWORK=scratch folder -DCHROMIUM=chromium or CHROMIUM-NOTFOUND
if(NOT CHROMIUM OR NOT EXISTS "${CHROMIUM}")
  message(FATAL_ERROR "chromium was not found when this tree was configured, so the dossier cannot be rendered: "
                      "install it (apt-get install chromium; .ci/install-packages does) and configure again")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(COPY ${DOSSIER}/ DESTINATION ${WORK}/dossier)
# Runs the page check on `dir`: it must pass, or (expect_pass FALSE) fail with a message matching
# `reason`, so that a broken copy fails for the defect put into it and not for another.
function(check_page dir expect_pass reason)
  execute_process(COMMAND ${CMAKE_COMMAND} -DDIR=${dir} -DCHROMIUM=${CHROMIUM} -DWORK=${WORK}
                          -P ${CMAKE_CURRENT_LIST_DIR}/report_page_check.cmake
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(expect_pass AND NOT rc EQUAL 0)
    message(FATAL_ERROR "the dossier ${dir} fails the page check:\n${out}${err}")
  elseif(NOT expect_pass AND (rc EQUAL 0 OR NOT "${out}${err}" MATCHES "${reason}"))
    message(FATAL_ERROR "the broken dossier ${dir} must fail the page check with '${reason}':\n${out}${err}")
  endif()
  message(STATUS "${dir}: ${out}${err}")
endfunction()
check_page(${WORK}/dossier TRUE "")

file(GLOB images RELATIVE ${WORK}/dossier ${WORK}/dossier/figures/*.png)
list(LENGTH images n_images)
if(n_images LESS 10)
  message(FATAL_ERROR "the dossier holds ${n_images} figures, not the 10 of Figs. 9-18")
endif()
foreach(broken link image)
  file(COPY ${WORK}/dossier/ DESTINATION ${WORK}/broken-${broken})
endforeach()
file(REMOVE ${WORK}/broken-link/trace/trace-matrix.json)
list(GET images 0 first_image)
file(WRITE ${WORK}/broken-image/${first_image} "not a PNG\n")  # the link resolves, the image does not decode
check_page(${WORK}/broken-link FALSE "broken link: index.html refers to 'trace/trace-matrix.json'")
check_page(${WORK}/broken-image FALSE "images that did not load in chromium: <img[^>]*${first_image}")
