# sdfc's JSON outputs (reflection, diagnostics, SARIF) against schemas/*.schema.json,
# with Debian's python3-jsonschema (tools/install-deps.sh).
add_test(NAME json_outputs_match_their_schemas
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py $<TARGET_FILE:sdfc> ${PROJECT_SOURCE_DIR})
