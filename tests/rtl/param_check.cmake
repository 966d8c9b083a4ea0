# Runs `verilator --lint-only` on one module as the top (its sources: the
# waivers, the package, the module and what it instantiates), with parameters
# set by -G, as lint and as the models are built (lint_expect.cmake). With
# EXPECT empty, both must be clean; otherwise both must refuse the parameters
# at elaboration with EXPECT (the module's own message).
#   cmake -DVERILATOR=... -DSOURCES=a.sv|rtl/x.sv -DTOP=x -DPARAMS=-GA=1|-GB=2 -DEXPECT=... -P param_check.cmake
include(${CMAKE_CURRENT_LIST_DIR}/lint_expect.cmake)
string(REPLACE "|" ";" params "${PARAMS}")
string(REPLACE "|" ";" sources "${SOURCES}")
rs_lint_expect("${sources}" "${TOP}" "${params}" "${EXPECT}" "parameter check")
