# cmake -DFILE=<path> -DPATTERN=<regex> -P file_contains.cmake: fails unless the file exists and
# its text matches the pattern.
if(NOT EXISTS "${FILE}")
  message(FATAL_ERROR "${FILE} does not exist")
endif()
file(READ "${FILE}" text)
if(NOT text MATCHES "${PATTERN}")
  message(FATAL_ERROR "${FILE} does not match '${PATTERN}':\n${text}")
endif()
