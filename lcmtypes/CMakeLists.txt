# Generates C++ headers and a Java jar (for lcm-spy) from the .lcm files listed here.
set(AEROCOSIM_LCM_FILES
  header_t.lcm tick_t.lcm done_t.lcm hello_t.lcm plant_state_t.lcm
  sensor_position_t.lcm sensor_attitude_t.lcm sensor_joint_t.lcm
  actuator_cmd_t.lcm reference_t.lcm event_t.lcm run_meta_t.lcm health_t.lcm resend_t.lcm
  omni_position_t.lcm omni_attitude_t.lcm omni_joints_t.lcm pose_setpoint_t.lcm realtime_t.lcm)

set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(hpp_files)
set(java_files)
set(lcm_paths)
foreach(f ${AEROCOSIM_LCM_FILES})
  get_filename_component(name ${f} NAME_WE)
  list(APPEND hpp_files ${gen_dir}/cpp/aerocosim/${name}.hpp)
  list(APPEND java_files ${gen_dir}/java/aerocosim/${name}.java)
  list(APPEND lcm_paths ${CMAKE_CURRENT_SOURCE_DIR}/${f})
endforeach()

add_custom_command(
  OUTPUT ${hpp_files}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${gen_dir}/cpp ${lcm_paths}
  DEPENDS ${lcm_paths}
  COMMENT "lcm-gen: C++ headers")
add_custom_target(aerocosim_lcmtypes_gen DEPENDS ${hpp_files})

add_library(aerocosim_lcmtypes INTERFACE)
add_dependencies(aerocosim_lcmtypes aerocosim_lcmtypes_gen)
target_include_directories(aerocosim_lcmtypes INTERFACE ${gen_dir}/cpp)
target_link_libraries(aerocosim_lcmtypes INTERFACE PkgConfig::LCM)

# Java classes of the same types, so lcm-spy decodes every channel.
set(LCM_JAR /usr/share/java/lcm.jar)
if(Java_JAVAC_EXECUTABLE AND Java_JAR_EXECUTABLE AND EXISTS ${LCM_JAR})
  set(types_jar ${PROJECT_BINARY_DIR}/share/aerocosim/aerocosim_types.jar)
  add_custom_command(
    OUTPUT ${types_jar}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}/java ${gen_dir}/classes ${PROJECT_BINARY_DIR}/share/aerocosim
    COMMAND ${LCM_GEN} --java --jpath ${gen_dir}/java ${lcm_paths}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAR} -d ${gen_dir}/classes ${java_files}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${types_jar} -C ${gen_dir}/classes .
    DEPENDS ${lcm_paths}
    COMMENT "lcm-gen + javac: aerocosim_types.jar")
  add_custom_target(aerocosim_lcmtypes_jar ALL DEPENDS ${types_jar})
  install(FILES ${types_jar} DESTINATION ${CMAKE_INSTALL_DATADIR}/aerocosim)
else()
  message(WARNING "javac/jar or ${LCM_JAR} not found: no Java types jar, lcm-spy will not decode")
endif()

# Python classes of the same types, for the log reader in python/ (aerocosim_log): the
# generated code needs only the standard library (struct, io) to decode.
set(AEROCOSIM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "where the Python packages are put together")
set(py_files ${AEROCOSIM_PYTHON_DIR}/aerocosim/__init__.py)
foreach(f ${AEROCOSIM_LCM_FILES})
  get_filename_component(name ${f} NAME_WE)
  list(APPEND py_files ${AEROCOSIM_PYTHON_DIR}/aerocosim/${name}.py)
endforeach()
add_custom_command(
  OUTPUT ${py_files}
  # lcm-gen adds to an existing __init__.py; a fresh one lists exactly the types of this build.
  COMMAND ${CMAKE_COMMAND} -E rm -f ${AEROCOSIM_PYTHON_DIR}/aerocosim/__init__.py
  COMMAND ${LCM_GEN} --python --ppath ${AEROCOSIM_PYTHON_DIR} ${lcm_paths}
  DEPENDS ${lcm_paths}
  COMMENT "lcm-gen: Python types")
add_custom_target(aerocosim_lcmtypes_python ALL DEPENDS ${py_files})
install(DIRECTORY ${AEROCOSIM_PYTHON_DIR}/aerocosim DESTINATION ${CMAKE_INSTALL_DATADIR}/aerocosim/python
        FILES_MATCHING PATTERN "*.py")
