# The Python log reader (aerocosim_log) beside the generated types (lcmtypes/), in
# <build>/python and, installed, <prefix>/share/aerocosim/python: one directory for PYTHONPATH.
set(reader_sources __init__.py log_file.py message_types.py reader.py arrays.py layouts.py dataframe.py)
set(reader_copies)
foreach(f ${reader_sources})
  add_custom_command(
    OUTPUT ${AEROCOSIM_PYTHON_DIR}/aerocosim_log/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/aerocosim_log/${f} ${AEROCOSIM_PYTHON_DIR}/aerocosim_log/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/aerocosim_log/${f})
  list(APPEND reader_copies ${AEROCOSIM_PYTHON_DIR}/aerocosim_log/${f})
endforeach()
# The message definitions, read by layouts.py (arrays() decodes a channel in one numpy call).
file(GLOB lcm_definitions ${PROJECT_SOURCE_DIR}/lcmtypes/*.lcm)
foreach(f ${lcm_definitions})
  get_filename_component(name ${f} NAME)
  add_custom_command(
    OUTPUT ${AEROCOSIM_PYTHON_DIR}/aerocosim_log/lcmtypes/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${f} ${AEROCOSIM_PYTHON_DIR}/aerocosim_log/lcmtypes/${name}
    DEPENDS ${f})
  list(APPEND reader_copies ${AEROCOSIM_PYTHON_DIR}/aerocosim_log/lcmtypes/${name})
endforeach()
add_custom_target(aerocosim_python ALL DEPENDS ${reader_copies})
add_dependencies(aerocosim_python aerocosim_lcmtypes_python)
install(DIRECTORY aerocosim_log DESTINATION ${CMAKE_INSTALL_DATADIR}/aerocosim/python FILES_MATCHING PATTERN "*.py")
install(FILES ${lcm_definitions} DESTINATION ${CMAKE_INSTALL_DATADIR}/aerocosim/python/aerocosim_log/lcmtypes)
