# Output writers: the background CSV writer's lossless formatting, ordering and failures.
rocketsim_test(test_output
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_csv_writer.cpp
  LIBS rocketsim_output)
