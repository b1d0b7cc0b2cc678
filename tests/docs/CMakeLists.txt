# The guides in docs/, run as scripts: every command they show must print and exit as they say.
apo_test(docs_authoring_test SOURCES authoring_test.cpp)
add_dependencies(docs_authoring_test apo)
