# SPDX-License-Identifier: GPL-3.0-or-later
# CLI tests of `sketch3d-cli hid replay`: run as
#   cmake -DCLI=<sketch3d-cli> -DDATA=<tests/data/hid> -DWORK=<scratch dir> -P hid_cli_test.cmake
file(MAKE_DIRECTORY ${WORK})

function(run_cli expect_rc out_var err_var)
  execute_process(COMMAND ${CLI} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "sketch3d-cli ${ARGN}: exit ${rc}, expected ${expect_rc}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${err_var} "${err}" PARENT_SCOPE)
endfunction()

function(expect_contains text part)
  string(FIND "${text}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${part}' in:\n${text}")
  endif()
endfunction()

function(expect_equal a b what)
  if(NOT "${a}" STREQUAL "${b}")
    message(FATAL_ERROR "${what}: got '${a}', expected '${b}'")
  endif()
endfunction()

# 1. Our synthetic recording through the HS610 descriptor, with display coordinates.
set(csv ${WORK}/hs610.csv)
run_cli(0 out err hid replay ${DATA}/synthetic/huion_hs610_256c_006d_lissajous.hid
        --viewport 800 600 --out ${csv})
file(STRINGS ${csv} rows)
list(LENGTH rows n)
expect_equal(${n} 401 "rows of the synthetic HS610 replay (header + 400)")
list(GET rows 0 header)
expect_equal("${header}" "time,u,v,pressure,tilt_x,tilt_y,in_range,tip,eraser,barrel,x,y" "header")
list(GET rows 1 first)
# u = 0.5 -> raw 16384 -> 16384/32767; a square tablet letterboxed into 800x600: x 100..700.
expect_equal("${first}" "0.000000,0.500015259,0.632984405,0,50,-40,0,0,0,0,400.009156,220.209357"
             "first row")
file(STRINGS ${csv} tips REGEX "^[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,1,")
list(LENGTH tips n)
expect_equal(${n} 360 "tip-down rows")

# 2. A real capture to stdout: every report a row, the eraser bit where SOURCES.md says.
run_cli(0 out err hid replay ${DATA}/ugee_m708_v2_28bd_0907.hid)
file(WRITE ${WORK}/ugee.csv "${out}")
file(STRINGS ${WORK}/ugee.csv rows)
list(LENGTH rows n)
expect_equal(${n} 5662 "rows of the UGEE replay")
file(STRINGS ${WORK}/ugee.csv erasers REGEX "^[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,1,")
list(LENGTH erasers n)
expect_equal(${n} 445 "eraser rows of the UGEE replay")
expect_contains("${err}" "5661 events, 5661 pen/touch rows")

# 3. Bad files: exit status 2, the file, the line and what is wrong.
run_cli(2 out err hid replay ${DATA}/wacom_intuos_s_ctl4100_056a_0374.hid)
expect_contains("${err}" "wacom_intuos_s_ctl4100_056a_0374.hid:")
expect_contains("${err}" "no pen collection found")

file(READ ${DATA}/xppen_artist_pro_16_gen2_28bd_095b.hid gen2)
string(REGEX MATCH "R: [^\n]*" rline "${gen2}")
file(WRITE ${WORK}/short.hid "# a report cut short\n${rline}\nN: x\nE: 0.000000 10 07 a0 00 00 00 00 00 00 00 00\nE: 0.005000 3 07 a0 00\n")
run_cli(2 out err hid replay ${WORK}/short.hid)
expect_contains("${err}" "short.hid:5: input report ID 7 is 3 bytes, the descriptor declares 10")

file(WRITE ${WORK}/badhex.hid "R: 2 05 0d\nE: 0.000000 2 07 zz\n")
run_cli(2 out err hid replay ${WORK}/badhex.hid)
expect_contains("${err}" "badhex.hid:2: event byte 'zz' is not a hex byte")

file(WRITE ${WORK}/unbalanced.hid "# comment\nR: 4 05 0d a1 01\n")
run_cli(2 out err hid replay ${WORK}/unbalanced.hid)
expect_contains("${err}" "unbalanced.hid:2: report descriptor byte 4: 1 collection(s) not closed")

run_cli(2 out err hid replay ${WORK}/missing.hid)
expect_contains("${err}" "missing.hid:0: cannot open file")

run_cli(2 out err hid replay ${DATA}/ugee_m708_v2_28bd_0907.hid --rotation 45)
expect_contains("${err}" "rotation 45 is not 0, 90, 180 or 270")
run_cli(2 out err hid replay ${DATA}/ugee_m708_v2_28bd_0907.hid --viewport 800)
expect_contains("${err}" "--viewport needs two values")

# 4. Rotation 180 mirrors both display coordinates of the same report.
run_cli(0 out err hid replay ${DATA}/synthetic/huion_hs610_256c_006d_lissajous.hid
        --viewport 800 600 --rotation 180 --out ${WORK}/r180.csv)
file(STRINGS ${WORK}/r180.csv rows)
list(GET rows 1 first)
expect_equal("${first}" "0.000000,0.500015259,0.632984405,0,50,-40,0,0,0,0,399.990844,379.790643"
             "first row rotated 180")
message(STATUS "hid CLI tests passed")
