# cmake -DTS_FILE=<file.ts> -P check_complete.cmake: fails when the .ts file has an unfinished or
# empty translation (vanished and obsolete entries are ignored; they are not shown).
file(READ "${TS_FILE}" ts)
string(REGEX MATCHALL "<translation type=\"unfinished\"" unfinished "${ts}")
string(REGEX MATCHALL "<translation>[ \t\r\n]*</translation>" empty "${ts}")
string(REGEX MATCHALL "<numerusform>[ \t\r\n]*</numerusform>" empty_forms "${ts}")
list(APPEND empty ${empty_forms})
string(REGEX MATCHALL "<message[ >]" messages "${ts}")
list(LENGTH unfinished n_unfinished)
list(LENGTH empty n_empty)
list(LENGTH messages n_messages)
if(n_messages EQUAL 0)
  message(FATAL_ERROR "${TS_FILE}: no messages (run the update_translations target)")
endif()
if(n_unfinished GREATER 0 OR n_empty GREATER 0)
  message(FATAL_ERROR "${TS_FILE}: ${n_unfinished} unfinished and ${n_empty} empty translations "
                      "of ${n_messages} messages")
endif()
message(STATUS "${TS_FILE}: all ${n_messages} messages translated")
