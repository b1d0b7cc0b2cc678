# The guides in docs/, run as scripts: every command they show must print and exit as they say.
apo_test(docs_authoring_test SOURCES authoring_test.cpp)
add_dependencies(docs_authoring_test apo)
# The worked example of a demon that docs/authoring.md shows whole.
apo_test(docs_example_demon_test SOURCES example_demon_test.cpp DEPS apo::frames)
