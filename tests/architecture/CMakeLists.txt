# The layer order of docs/ARCHITECTURE.md, checked on every include of core/ and engine/.
add_test(NAME architecture.layer-order
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
