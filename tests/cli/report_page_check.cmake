# Checks a dossier of `andi report` (dsn~report-browser-check~1); fails with a message naming the
# first problem.
#   -DDIR=dossier folder  -DCHROMIUM=path to chromium  -DWORK=scratch folder
#   -DLINKS_ONLY=ON       only the first check (no browser)
# 1. Every relative href and src of DIR/index.html names an existing file (no browser needed).
# 2. Headless Chromium's DOM after the page's load script: the title and every piece's heading,
#    every image marked loaded (data-images-broken="0", data-images-loaded = the number of <img>).
# 3. Its screenshot is at least 3 times the size of a blank page's at the same window size (a
#    blank 1280 x 4000 page gives some 23 kB of PNG, the dossier some hundreds).
file(READ "${DIR}/index.html" page)

string(REGEX MATCHALL "[ \n](href|src)=\"[^\"]*\"" references "${page}")
set(images 0)
foreach(reference ${references})
  string(REGEX REPLACE "^[ \n](href|src)=\"([^\"]*)\"$" "\\2" target "${reference}")
  if(reference MATCHES "^[ \n]src=")
    math(EXPR images "${images} + 1")
  endif()
  string(REGEX REPLACE "[?#].*$" "" file "${target}")
  # A fragment, a scheme (https:, data:) or an absolute path is not a file of the dossier.
  if(file STREQUAL "" OR target MATCHES "^#" OR target MATCHES "^[A-Za-z][A-Za-z0-9+.-]*:" OR target MATCHES "^/")
    continue()
  endif()
  string(REPLACE "&amp;" "&" file "${file}")
  if(NOT EXISTS "${DIR}/${file}")
    message(FATAL_ERROR "broken link: index.html refers to '${target}', and ${DIR}/${file} does not exist")
  endif()
endforeach()

if(LINKS_ONLY)
  list(LENGTH references n_references)
  message(STATUS "every one of the ${n_references} references of ${DIR}/index.html resolves")
  return()
endif()
if(NOT CHROMIUM)
  message(FATAL_ERROR "no chromium given")
endif()
set(flags --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir=${WORK}/chromium-profile)
execute_process(COMMAND ${CHROMIUM} ${flags} --virtual-time-budget=10000 --dump-dom "file://${DIR}/index.html"
                RESULT_VARIABLE rc OUTPUT_VARIABLE dom ERROR_VARIABLE chromium_log TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chromium --dump-dom exited ${rc}:\n${chromium_log}")
endif()
foreach(heading "<h1>andi [^<]*: reviewer's dossier</h1>" "<h2 id=\"trace\">" "<h2 id=\"claims\">" "<h2 id=\"bounds\">"
                "<h2 id=\"golden\">" "<h2 id=\"figures\">" "<h2 id=\"conformance\">" "<h2 id=\"coverage\">" "<h2 id=\"robustness\">")
  if(NOT dom MATCHES "${heading}")
    message(FATAL_ERROR "the rendered page has no '${heading}'")
  endif()
endforeach()
if(NOT dom MATCHES "data-images-broken=\"0\"")
  string(REGEX MATCHALL "<img[^>]*data-loaded=\"no\"[^>]*>" broken "${dom}")
  message(FATAL_ERROR "images that did not load in chromium: ${broken}")
endif()
if(NOT dom MATCHES "data-images-loaded=\"${images}\"")
  message(FATAL_ERROR "the page has ${images} images, chromium did not mark them all loaded")
endif()

file(WRITE "${WORK}/blank.html" "<!DOCTYPE html><html><body></body></html>\n")
foreach(shot blank dossier)
  if(shot STREQUAL blank)
    set(url "file://${WORK}/blank.html")
  else()
    set(url "file://${DIR}/index.html")
  endif()
  file(REMOVE "${WORK}/${shot}.png")
  execute_process(COMMAND ${CHROMIUM} ${flags} --window-size=1280,4000 --screenshot=${WORK}/${shot}.png "${url}"
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE chromium_log TIMEOUT 120)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/${shot}.png")
    message(FATAL_ERROR "chromium --screenshot of ${url} failed (${rc}):\n${chromium_log}")
  endif()
  file(SIZE "${WORK}/${shot}.png" size_${shot})
endforeach()
math(EXPR needed "3 * ${size_blank}")
if(size_dossier LESS needed)
  message(FATAL_ERROR "the screenshot of the dossier is ${size_dossier} bytes, a blank page's ${size_blank}: "
                      "the page did not render")
endif()
list(LENGTH references n_references)
message(STATUS "dossier renders: ${n_references} references, ${images} images loaded, screenshot ${size_dossier} bytes "
               "(blank page ${size_blank} bytes)")
