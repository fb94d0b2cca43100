# Output writers: the background CSV writer's lossless formatting, ordering and failures.
rocketsim_test(test_output
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_csv_writer.cpp
  LIBS rocketsim_output)

# summary.json of real runs against docs/summary.schema.json (Debian's python3-jsonschema),
# and the column tables of docs/outputs.md against the files' headers.
add_test(NAME SummarySchema
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_summary_schema.py
          ${PROJECT_SOURCE_DIR}/docs/summary.schema.json ${PROJECT_SOURCE_DIR}/docs/outputs.md)
set_tests_properties(SummarySchema PROPERTIES ENVIRONMENT "ROCKETSIM_BINARY=$<TARGET_FILE:rocketsim>" TIMEOUT 300)
