# rs_lint_expect(SOURCES TOP PARAMS EXPECT WHAT): runs `verilator --lint-only`
# on TOP (SOURCES and PARAMS: lists) twice, as the lint test runs it (-Wall)
# and as the models are built (-Wno-fatal -Werror-USERFATAL). With EXPECT
# empty both must be clean (no message, exit 0); otherwise both must fail
# (non-zero exit) and print EXPECT, a literal string: the unit's own message,
# so that a refusal is for the reason the test names. Stops with WHAT failed.
# Included by param_check.cmake and table_check.cmake.
function(rs_lint_expect sources top params expect what)
  set(failed FALSE)
  foreach(mode lint build)
    if(mode STREQUAL "lint")
      set(flags -Wall)
    else()
      set(flags -Wno-fatal -Werror-USERFATAL)
    endif()
    execute_process(
      COMMAND ${VERILATOR} --lint-only ${flags} ${sources} --top-module ${top} ${params}
      RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    string(STRIP "${out}${err}" messages)
    if(expect STREQUAL "")
      if(NOT rc EQUAL 0 OR NOT messages STREQUAL "")
        message("${mode}: ${top} ${params} should be clean (exit ${rc}):\n${messages}")
        set(failed TRUE)
      else()
        message("${mode}: ${top} ${params}: clean")
      endif()
    else()
      string(FIND "${messages}" "${expect}" at)
      if(rc EQUAL 0 OR at EQUAL -1)
        message("${mode}: ${top} ${params} should be refused with \"${expect}\" (exit ${rc}):\n${messages}")
        set(failed TRUE)
      else()
        message("${mode}: ${top} ${params}: refused (exit ${rc}): ${expect}")
      endif()
    endif()
  endforeach()
  if(failed)
    message(FATAL_ERROR "${what} failed")
  endif()
endfunction()
