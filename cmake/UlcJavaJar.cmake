# cmake -P helper for apps/lcm: compiles the lcm-gen Java sources in SRC against CLASSPATH into
# CLASSES and packs them into the jar OUT (a glob, which add_custom_command cannot do itself).
file(GLOB_RECURSE sources ${SRC}/*.java)
execute_process(COMMAND ${JAVAC} -nowarn -cp ${CLASSPATH} -d ${CLASSES} ${sources}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "javac failed on the LCM types (${rc})")
endif()
execute_process(COMMAND ${JAR} cf ${OUT} -C ${CLASSES} . RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "jar failed (${rc})")
endif()
