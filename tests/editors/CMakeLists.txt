# editors/sdf.tmLanguage.json (the TextMate grammar for VS Code, Sublime and GitHub)
# against grammar/sdf.ebnf, grammar/reference.md and the examples. Python's standard
# library only; Debian's /usr/bin/python3 is preferred over one found on PATH.
find_program(SDFC_PYTHON3 NAMES python3 HINTS /usr/bin)
if(SDFC_PYTHON3)
  add_test(NAME textmate_grammar_matches_ebnf
           COMMAND ${SDFC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_textmate_grammar.py ${PROJECT_SOURCE_DIR})
else()
  message(STATUS "python3 not found: the test textmate_grammar_matches_ebnf is not added")
endif()
