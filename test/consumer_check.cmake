# Installs the built library into a scratch prefix, then configures, builds and runs a consumer
# project against it; then moves the prefix elsewhere and runs the installed sgsoft_match from
# there on the shipped example shapes: the apps must find their libraries and the installed
# model from wherever the prefix ends up.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -DCMAKE_PREFIX_PATH=${WORK}/prefix
                        -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}"
                        -DCMAKE_CXX_COMPILER=${CONSUMER_COMPILER} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer configure failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build -j2 RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer build failed")
endif()
execute_process(COMMAND ${WORK}/build/consumer RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer run failed")
endif()

# The installed app, from a moved prefix, with no hint of the build or source tree.
file(RENAME ${WORK}/prefix ${WORK}/moved)
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=SGSOFT_MODEL --unset=LD_LIBRARY_PATH
                        ${WORK}/moved/bin/sgsoft_match ${DATA}/human_a.off ${DATA}/human_b.off --map ${WORK}/map.txt
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "installed sgsoft_match failed (${rc}): ${out}${err}")
endif()
if(NOT out MATCHES "model ${WORK}/moved/share/pcl_sgsoft/models/")
  message(FATAL_ERROR "installed sgsoft_match did not use the installed model:\n${out}")
endif()
file(STRINGS ${WORK}/map.txt map)
file(STRINGS ${DATA}/human_a.off off LIMIT_COUNT 2)
list(GET off 1 counts)
string(REGEX MATCH "^[0-9]+" vertices "${counts}")
list(LENGTH map lines)
if(NOT lines EQUAL vertices)
  message(FATAL_ERROR "installed sgsoft_match wrote ${lines} map lines for ${vertices} source vertices")
endif()
message(STATUS "installed sgsoft_match from a moved prefix: ${lines} map lines, model from the prefix")
