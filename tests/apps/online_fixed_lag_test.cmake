# artis_online --track.fixed_lag L (docs/ONLINE.md, "Fixed lag"): every
# estimate line carries fixed_lag, lagged_frame, lagged_action,
# lagged_action_id, lagged_probability and lagged_confidence; lagged_frame = frame - L from
# frame L on (-1 before), the lagged action is a name of the summary's
# actions with its id, a probability in [0, 1] and a confidence in
# [0, probability]. Without the flag, and for a paper method with it, the
# fields say "no lag" (0, -1, "", -1, 0, 0). A
# negative L is an error line and exit 2. On the demo task with the
# model-free seqslam features (1 s a run).
cmake_policy(VERSION 3.22)  # CMP0054: quoted strings are not variables
set(REF ${DATA}/run00.mp4)
set(OBS ${DATA}/run01.mp4)
set(LAG 5)

# Runs artis_online with ${ARGN}; sets `lines` (stdout's lines) and `rc`.
function(online)
  execute_process(COMMAND ${ONLINE} ${REF} --ref-labels ${DATA}/run00.csv
                          --actions ${DATA}/actions.txt --source ${OBS} ${ARGN}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # One JSON object per line (brackets balance on each line, so the list
  # splits at the line ends only).
  string(REGEX REPLACE "\n$" "" out "${out}")
  string(REPLACE "\n" ";" out "${out}")
  set(lines "${out}" PARENT_SCOPE)
  set(rc "${code}" PARENT_SCOPE)
  set(stderr "${err}" PARENT_SCOPE)
endfunction()

# Checks the lagged fields of every estimate line for lag ${lag} (0: none);
# returns in `with_action` the lines with a lagged action.
function(check_lines lag what)
  list(GET lines -1 summary)
  string(JSON type GET "${summary}" type)
  if(NOT type STREQUAL "summary")
    message(FATAL_ERROR "${what}: last line is not the summary: ${summary}")
  endif()
  string(JSON num_actions LENGTH "${summary}" actions)
  set(estimates 0)
  set(with 0)
  foreach(line IN LISTS lines)
    string(JSON type GET "${line}" type)
    if(NOT type STREQUAL "estimate")
      continue()
    endif()
    math(EXPR estimates "${estimates} + 1")
    foreach(key fixed_lag lagged_frame lagged_action lagged_action_id lagged_probability
                lagged_confidence)
      string(JSON value ERROR_VARIABLE missing GET "${line}" ${key})
      if(missing)
        message(FATAL_ERROR "${what}: no ${key} in ${line}")
      endif()
      set(${key} "${value}")
    endforeach()
    string(JSON frame GET "${line}" frame)
    if(NOT fixed_lag EQUAL lag)
      message(FATAL_ERROR "${what}: fixed_lag ${fixed_lag}, want ${lag}: ${line}")
    endif()
    set(want_frame -1)
    if(lag GREATER 0 AND frame GREATER_EQUAL lag)
      math(EXPR want_frame "${frame} - ${lag}")
    endif()
    if(NOT lagged_frame EQUAL want_frame)
      message(FATAL_ERROR "${what}: frame ${frame}: lagged_frame ${lagged_frame}, want "
                          "${want_frame}")
    endif()
    if(lagged_action_id GREATER_EQUAL 0)
      if(lagged_frame LESS 0 OR lagged_action_id GREATER_EQUAL num_actions)
        message(FATAL_ERROR "${what}: frame ${frame}: lagged_action_id ${lagged_action_id}")
      endif()
      string(JSON name GET "${summary}" actions ${lagged_action_id})
      if(NOT lagged_action STREQUAL name)
        message(FATAL_ERROR "${what}: frame ${frame}: lagged_action '${lagged_action}', "
                            "action ${lagged_action_id} is '${name}'")
      endif()
      if(lagged_probability LESS 0 OR lagged_probability GREATER 1)
        message(FATAL_ERROR "${what}: frame ${frame}: lagged_probability "
                            "${lagged_probability}")
      endif()
      if(lagged_confidence LESS 0 OR lagged_confidence GREATER lagged_probability)
        message(FATAL_ERROR "${what}: frame ${frame}: lagged_confidence "
                            "${lagged_confidence} (probability ${lagged_probability})")
      endif()
      math(EXPR with "${with} + 1")
    elseif(NOT lagged_action STREQUAL "" OR NOT lagged_action_id EQUAL -1 OR
           NOT lagged_probability EQUAL 0 OR NOT lagged_confidence EQUAL 0)
      message(FATAL_ERROR "${what}: frame ${frame}: no lagged action but '${lagged_action}' "
                          "${lagged_action_id} ${lagged_probability} ${lagged_confidence}")
    endif()
  endforeach()
  string(JSON processed GET "${summary}" processed)
  if(NOT estimates EQUAL processed OR estimates LESS 300)
    message(FATAL_ERROR "${what}: ${estimates} estimate lines, ${processed} processed")
  endif()
  set(with_action ${with} PARENT_SCOPE)
  set(num_estimates ${estimates} PARENT_SCOPE)
endfunction()

set(TRACK --method track --online.track_features.method seqslam)

online(${TRACK} --track.fixed_lag ${LAG})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "artis_online --track.fixed_lag ${LAG} failed (${rc}):\n${stderr}")
endif()
check_lines(${LAG} "track, lag ${LAG}")
# Every frame from L on has a lagged step on this run (329 of 334 measured).
math(EXPR lagged_frames "${num_estimates} - ${LAG}")
if(with_action LESS lagged_frames)
  message(FATAL_ERROR "only ${with_action} of ${lagged_frames} frames have a lagged action")
endif()

online(${TRACK})
check_lines(0 "track, no lag")
if(NOT with_action EQUAL 0)
  message(FATAL_ERROR "${with_action} lagged actions without --track.fixed_lag")
endif()

online(--method seqslam --track.fixed_lag ${LAG})
check_lines(0 "seqslam with --track.fixed_lag")
if(NOT with_action EQUAL 0)
  message(FATAL_ERROR "${with_action} lagged actions from the paper's seqslam")
endif()

online(${TRACK} --track.fixed_lag -1)
list(GET lines -1 error)
if(NOT rc EQUAL 2 OR NOT error MATCHES "\"type\":\"error\"" OR NOT error MATCHES "fixed_lag")
  message(FATAL_ERROR "--track.fixed_lag -1: exit ${rc}, last line ${error}")
endif()
