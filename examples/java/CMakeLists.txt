# The Java controller example (docs/messages.md): HoverController takes aerocosim-controller's
# place in a run (aerocosim run ... --controller-cmd), built against LCM's Java bindings
# (Debian liblcm-java) and the jar of our generated types.
set(LCM_JAR /usr/share/java/lcm.jar)
if(Java_JAVAC_EXECUTABLE AND Java_JAR_EXECUTABLE AND EXISTS ${LCM_JAR} AND TARGET aerocosim_lcmtypes_jar)
  set(types_jar ${PROJECT_BINARY_DIR}/share/aerocosim/aerocosim_types.jar)
  set(examples_jar ${PROJECT_BINARY_DIR}/share/aerocosim/aerocosim_examples.jar)
  set(classes ${CMAKE_CURRENT_BINARY_DIR}/classes)
  set(sources ${CMAKE_CURRENT_SOURCE_DIR}/AerocosimParticipant.java ${CMAKE_CURRENT_SOURCE_DIR}/HoverLaw.java
              ${CMAKE_CURRENT_SOURCE_DIR}/HoverController.java)
  add_custom_command(
    OUTPUT ${examples_jar}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${classes}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${classes}
    COMMAND ${Java_JAVAC_EXECUTABLE} -Xlint:all -Werror -cp ${LCM_JAR}:${types_jar} -d ${classes} ${sources}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${examples_jar} -C ${classes} .
    DEPENDS ${sources} ${types_jar}
    COMMENT "javac: aerocosim_examples.jar (the Java controller example)")
  add_custom_target(aerocosim_java_examples ALL DEPENDS ${examples_jar})
  add_dependencies(aerocosim_java_examples aerocosim_lcmtypes_jar)
  set(AEROCOSIM_JAVA_EXAMPLES_JAR ${examples_jar} CACHE INTERNAL "the Java controller example's jar")
  install(FILES ${examples_jar} DESTINATION ${CMAKE_INSTALL_DATADIR}/aerocosim)
else()
  unset(AEROCOSIM_JAVA_EXAMPLES_JAR CACHE)
  message(WARNING "javac/jar or ${LCM_JAR} not found: the Java controller example is not built (apt install default-jdk-headless liblcm-java)")
endif()
