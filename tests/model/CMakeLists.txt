# Every *_test.cc in this folder is part of the module's test executable.
file(GLOB ROBODYN_MODEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
robodyn_test(robodyn_model_tests SOURCES ${ROBODYN_MODEL_TESTS} LIBS robodyn_model)
# urdfdom's verdicts on the URDF corpus, checked against check_urdf itself (liburdfdom-tools).
add_test(NAME model.urdf_corpus_urdfdom
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/urdf_corpus_urdfdom_test.sh ${PROJECT_SOURCE_DIR}/tests/data/urdf_corpus)
