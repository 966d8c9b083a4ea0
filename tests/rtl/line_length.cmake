# Fails on a line longer than MAX columns in any of FILES (the RTL's limit, 100;
# the files are ASCII, so a byte is a column).
#   cmake -DMAX=100 -DFILES=a.sv|b.sv -P line_length.cmake
string(REPLACE "|" ";" files "${FILES}")
string(REPEAT "." ${MAX} dots)
set(failed FALSE)
foreach(f ${files})
  file(STRINGS ${f} long REGEX "^${dots}.")
  if(NOT "${long}" STREQUAL "")
    message("${f}: a line longer than ${MAX} columns (awk 'length > ${MAX}' shows them)")
    set(failed TRUE)
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "lines longer than ${MAX} columns")
endif()
