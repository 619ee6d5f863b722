# artis_match end to end: outputs, config files, feature cache, bad inputs.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

function(run expect_ok)
  execute_process(COMMAND ${MATCH} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  set(last_out "${out}" PARENT_SCOPE)
  set(last_err "${err}" PARENT_SCOPE)
  if(expect_ok AND NOT rc EQUAL 0)
    message(FATAL_ERROR "artis_match ${ARGN} failed (${rc}):\n${err}")
  endif()
  if(NOT expect_ok AND rc EQUAL 0)
    message(FATAL_ERROR "artis_match ${ARGN} should have failed:\n${out}")
  endif()
endfunction()

set(REF ${DATA}/run00.mp4)
set(OBS ${DATA}/run01.mp4)
run(TRUE ${REF} ${OBS} --method seqslam --ref-labels ${DATA}/run00.csv
    --obs-labels ${DATA}/run01.csv --out ${OUT}/m.csv --plot ${OUT}/m.png
    --matrix ${OUT}/m.h5 --cache ${OUT}/cache --json --no-progress)
foreach(f m.csv m.png m.h5)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "missing output ${f}")
  endif()
endforeach()
# The first line records what reproduces the matches: "# artis <version>
# config: <--print-config's JSON>"; then the CSV.
file(READ ${OUT}/m.csv csv)
string(REGEX MATCH "^# artis ([^ \n]+) config: ([^\n]*)\nobs_frame,ref_frame,score\n" head
       "${csv}")
if(NOT head)
  string(SUBSTRING "${csv}" 0 300 start)
  message(FATAL_ERROR "bad CSV head '${start}'")
endif()
set(csv_config "${CMAKE_MATCH_2}")
string(JSON csv_version GET "${last_out}" artis_version)
if(NOT CMAKE_MATCH_1 STREQUAL csv_version)
  message(FATAL_ERROR "CSV version '${CMAKE_MATCH_1}', JSON '${csv_version}'")
endif()
string(JSON csv_ds GET "${csv_config}" "seqslam.search.ds")
if(NOT csv_ds EQUAL 10)
  message(FATAL_ERROR "CSV config seqslam.search.ds '${csv_ds}'")
endif()
file(STRINGS ${OUT}/m.csv lines)
list(LENGTH lines n)
if(n LESS 50)
  message(FATAL_ERROR "only ${n} CSV lines")
endif()
# The recorded configuration reproduces the matches (--config; --out given
# again so that the second CSV goes elsewhere).
file(WRITE ${OUT}/m_config.json "${csv_config}")
run(TRUE ${REF} ${OBS} --config ${OUT}/m_config.json --out ${OUT}/m_again.csv
    --plot ${OUT}/m_again.png --matrix ${OUT}/m_again.h5)
file(READ ${OUT}/m_again.csv csv_again)
string(REGEX REPLACE "^[^\n]*\n" "" rows "${csv}")
string(REGEX REPLACE "^[^\n]*\n" "" rows_again "${csv_again}")
if(NOT rows STREQUAL rows_again)
  message(FATAL_ERROR "the recorded configuration gave other matches")
endif()
string(JSON method GET "${last_out}" method)
if(NOT method STREQUAL "seqslam")
  message(FATAL_ERROR "JSON method '${method}'")
endif()
# Known answers on this fixture (artis_synth kallax, 2 runs, 160x90, seed 3;
# measured 2026-12: precision 1.0, recall 5/6 = 0.83, frame precision 0.715): thresholds a little below.
string(JSON precision GET "${last_out}" class_coverage fixed precision)
string(JSON recall GET "${last_out}" class_coverage fixed recall)
string(JSON frame_precision GET "${last_out}" frames precision)
if(precision LESS 0.95 OR recall LESS 0.8 OR frame_precision LESS 0.65)
  message(FATAL_ERROR "class coverage precision ${precision} (>= 0.95), recall ${recall} "
                      "(>= 0.8), frame precision ${frame_precision} (>= 0.65)")
endif()
file(GLOB cached ${OUT}/cache/*.h5)
list(LENGTH cached ncached)
if(NOT ncached EQUAL 2)
  message(FATAL_ERROR "expected 2 cached feature files, got ${ncached}")
endif()

# A nested JSON config sets matcher options; the JSON output records them.
file(WRITE ${OUT}/config.json "{\"seqslam\": {\"search\": {\"ds\": 14}}}")
run(TRUE ${REF} ${OBS} --method seqslam --config ${OUT}/config.json --cache ${OUT}/cache
    --json --no-progress)
string(JSON ds GET "${last_out}" options seqslam search ds)
if(NOT ds EQUAL 14)
  message(FATAL_ERROR "config file ignored: ds = ${ds}")
endif()
# A flag overrides the config file.
run(TRUE ${REF} ${OBS} --method seqslam --config ${OUT}/config.json --seqslam.search.ds 8
    --cache ${OUT}/cache --json --no-progress)
string(JSON ds GET "${last_out}" options seqslam search ds)
if(NOT ds EQUAL 8)
  message(FATAL_ERROR "flag did not override the config: ds = ${ds}")
endif()

# The feature flags reach the features of the matcher's method: the track
# matcher's stack takes --features.stack.weights (a second stack file in the
# feature cache, whose key holds the stack's options; once they were
# ignored unless --feature-method stack was given).
foreach(weights "" "1,3")
  set(extra)
  if(weights)
    set(extra --features.stack.weights ${weights})
  endif()
  run(TRUE ${REF} ${OBS} --method track --video.end_frame 12 --cache ${OUT}/stack_cache
      ${extra} --no-progress --out ${OUT}/track.csv)
endforeach()
file(GLOB stacks ${OUT}/stack_cache/run00.stack.*.h5)
list(LENGTH stacks n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "--features.stack.weights did not reach the track matcher's stack: "
                      "${n} cached stack file(s) of run00 for two weights")
endif()

# Bad inputs: non-zero exit and a message naming the problem.
run(FALSE ${DATA}/missing.mp4 ${OBS} --method seqslam --no-progress)
if(NOT last_err MATCHES "missing.mp4")
  message(FATAL_ERROR "missing file not named: ${last_err}")
endif()
run(FALSE ${REF} ${OBS} --method sift)
run(FALSE ${REF} ${OBS} --method seqslam --seqslam.search.ds -4 --no-progress)
if(NOT last_err MATCHES "ds")
  message(FATAL_ERROR "bad option not named: ${last_err}")
endif()
file(WRITE ${OUT}/bad.csv "action,start,end\nfly,0,3\n")
# The error comes before any work: the --out file named is never written.
run(FALSE ${REF} ${OBS} --method seqslam --ref-labels ${OUT}/bad.csv
    --obs-labels ${DATA}/run01.csv --actions ${DATA}/actions.txt --no-progress
    --out ${OUT}/never.csv)
if(NOT last_err MATCHES "bad.csv:2")
  message(FATAL_ERROR "bad label file not named: ${last_err}")
endif()
if(EXISTS ${OUT}/never.csv)
  message(FATAL_ERROR "output written despite the error")
endif()
message(STATUS "artis_match CLI OK")
