# Installs three.js from the npm registry into NPM_DIR and copies the module files the view page
# imports into OUT. When npm is missing or the registry unreachable it says so loudly and writes
# OUT/three.missing with the reason (suitkf view and the browser test report it); the rest of the
# build goes on, and the next build tries again (no stamp is written).
# cmake -DNPM=... -DNPM_DIR=... -DOUT=... -DVERSION=... -P fetch_three.cmake
file(MAKE_DIRECTORY ${OUT})
file(REMOVE ${OUT}/three.missing)

function(three_missing)
  string(CONCAT reason ${ARGV})
  file(WRITE ${OUT}/three.missing "${reason}\n")
  message(WARNING "\n*** suitkf view: three.js is NOT installed: ${reason}\n"
                  "*** The view page will not draw; suitkf view refuses to start and the browser "
                  "test fails until a build can reach the npm registry.\n")
endfunction()

if(NOT NPM)
  three_missing("npm is not installed (apt-get install npm), so three.js could not be fetched")
  return()
endif()
set(pkg ${NPM_DIR}/node_modules/three)
set(have_version "")
if(EXISTS ${pkg}/package.json)
  file(READ ${pkg}/package.json package_json)
  string(JSON have_version ERROR_VARIABLE json_error GET "${package_json}" version)
endif()
if(NOT have_version STREQUAL VERSION)
  file(MAKE_DIRECTORY ${NPM_DIR})
  execute_process(
    COMMAND ${NPM} install --prefix ${NPM_DIR} --no-audit --no-fund --no-package-lock
            --fetch-retries=1 --fetch-timeout=30000 three@${VERSION}
    RESULT_VARIABLE npm_result
    OUTPUT_VARIABLE npm_output
    ERROR_VARIABLE npm_error
    TIMEOUT 300)
  if(NOT npm_result EQUAL 0 OR NOT EXISTS ${pkg}/build/three.module.js)
    string(STRIP "${npm_error}" npm_tail)
    string(REGEX REPLACE ".*\n" "" npm_tail "${npm_tail}")  # its last line says why
    if(npm_tail STREQUAL "")
      set(npm_tail "npm said nothing")
    endif()
    three_missing("npm install three@${VERSION} failed (${npm_result}): the npm registry is "
                  "unreachable or refused it: ${npm_tail}")
    return()
  endif()
endif()
file(COPY_FILE ${pkg}/build/three.module.js ${OUT}/three.module.js ONLY_IF_DIFFERENT)
if(EXISTS ${pkg}/build/three.core.js)
  file(COPY_FILE ${pkg}/build/three.core.js ${OUT}/three.core.js ONLY_IF_DIFFERENT)
endif()
file(COPY_FILE ${pkg}/examples/jsm/controls/OrbitControls.js ${OUT}/OrbitControls.js
     ONLY_IF_DIFFERENT)
file(COPY_FILE ${pkg}/LICENSE ${OUT}/three.LICENSE ONLY_IF_DIFFERENT)
file(WRITE ${OUT}/three.stamp "three ${VERSION}\n")
