# Every relative link and #anchor in the repository's Markdown resolves
# (tests/doc_links_test.py). docs.links.detects runs the checker on a fixture
# with four broken links and requires it to name each of them.
find_program(FLYPATH_PYTHON3 python3)
set(doc_links_fixture ${CMAKE_CURRENT_SOURCE_DIR}/data/doc_links)
if(FLYPATH_PYTHON3)
    add_test(NAME docs.links
             COMMAND ${FLYPATH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/doc_links_test.py
                     ${PROJECT_SOURCE_DIR})
    add_test(NAME docs.links.detects
             COMMAND ${FLYPATH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/doc_links_test.py
                     ${doc_links_fixture} ${doc_links_fixture}/links.md.in)
    set_tests_properties(docs.links.detects PROPERTIES PASS_REGULAR_EXPRESSION
        "links.md.in:6: link to 'nowhere.md': no file nowhere.md
links.md.in:6: link to '#no-such-heading': links.md.in has no heading '#no-such-heading'
links.md.in:7: link to '../REFERENCE.md#not-there': ../REFERENCE.md has no heading '#not-there'
links.md.in:15: link to 'missing-reference.md': no file missing-reference.md
1 Markdown files, 9 links, 4 broken links")
else()
    foreach(name docs.links docs.links.detects)
        add_test(NAME ${name}
                 COMMAND sh -c "echo 'SKIPPED: needs python3 (apt-get install python3)'; exit 77")
    endforeach()
endif()
set_tests_properties(docs.links docs.links.detects PROPERTIES
    SKIP_RETURN_CODE 77 LABELS docs TIMEOUT 30)
