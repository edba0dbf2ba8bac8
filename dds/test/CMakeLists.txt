# The IDL against rosidl's definitions (no DDS needed, but the generated IDL is the build's).
add_test(NAME dds_idl_matches_rosidl
         COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/test_rosidl_dds.py" "${PROJECT_SOURCE_DIR}"
                 "${mrtt_dds_idl_generated}")
set_tests_properties(dds_idl_matches_rosidl PROPERTIES LABELS dds)
