# Runs `verilator --lint-only` on one module as the top (its sources: the
# waivers, the package, the module and what it instantiates), with parameters set by
# -G, twice: as the lint test runs it (-Wall) and as the models are built
# (-Wno-fatal -Werror-USERFATAL). With EXPECT empty, both must be clean (no
# message, exit 0). Otherwise both must fail (non-zero exit) and print EXPECT
# (a literal string, the module's own message): the parameters are refused at
# elaboration, and for the reason the test names.
#   cmake -DVERILATOR=... -DSOURCES=a.sv|rtl/x.sv -DTOP=x -DPARAMS=-GA=1|-GB=2 -DEXPECT=... -P param_check.cmake
string(REPLACE "|" ";" params "${PARAMS}")
string(REPLACE "|" ";" sources "${SOURCES}")
set(failed FALSE)
foreach(mode lint build)
  if(mode STREQUAL "lint")
    set(flags -Wall)
  else()
    set(flags -Wno-fatal -Werror-USERFATAL)
  endif()
  execute_process(
    COMMAND ${VERILATOR} --lint-only ${flags} ${sources} --top-module ${TOP} ${params}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(STRIP "${out}${err}" messages)
  if(EXPECT STREQUAL "")
    if(NOT rc EQUAL 0 OR NOT messages STREQUAL "")
      message("${mode}: ${TOP} ${params} should be clean (exit ${rc}):\n${messages}")
      set(failed TRUE)
    else()
      message("${mode}: ${TOP} ${params}: clean")
    endif()
  else()
    string(FIND "${messages}" "${EXPECT}" at)
    if(rc EQUAL 0 OR at EQUAL -1)
      message("${mode}: ${TOP} ${params} should be refused with \"${EXPECT}\" (exit ${rc}):\n${messages}")
      set(failed TRUE)
    else()
      message("${mode}: ${TOP} ${params}: refused (exit ${rc}): ${EXPECT}")
    endif()
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "parameter check failed")
endif()
