# The Python packages beside the generated types (lcmtypes/), in <build>/python and, installed,
# <prefix>/share/aerocosim/python: one directory for PYTHONPATH. aerocosim_log reads run logs,
# aerocosim_bus takes part in a run over udpm (docs/python.md).
set(python_sources
    aerocosim_log/__init__.py aerocosim_log/log_file.py aerocosim_log/message_types.py aerocosim_log/reader.py
    aerocosim_log/arrays.py aerocosim_log/layouts.py aerocosim_log/dataframe.py
    aerocosim_bus/__init__.py aerocosim_bus/udpm.py aerocosim_bus/participant.py)
set(reader_copies)
foreach(f ${python_sources})
  add_custom_command(
    OUTPUT ${AEROCOSIM_PYTHON_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${AEROCOSIM_PYTHON_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND reader_copies ${AEROCOSIM_PYTHON_DIR}/${f})
endforeach()
# The message definitions, read by layouts.py (arrays() decodes a channel in one numpy call).
set(lcm_definitions ${AEROCOSIM_LCM_FILES})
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
install(DIRECTORY aerocosim_log aerocosim_bus DESTINATION ${CMAKE_INSTALL_DATADIR}/aerocosim/python FILES_MATCHING PATTERN "*.py")
install(FILES ${lcm_definitions} DESTINATION ${CMAKE_INSTALL_DATADIR}/aerocosim/python/aerocosim_log/lcmtypes)
