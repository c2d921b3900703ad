# CSV tables and whole text files: the one CSV writer (CsvTable: numbers that read back exactly,
# RFC 4180 quoting, files renamed into place), the reader of what it writes, and whole text files
# read or written atomically. Shared by the campaign store (study) and the reports, so that
# neither writes its tables with the other's code; depends on nothing of ours.
add_library(dmls_csv STATIC
  csv_reader.cpp
  csv_table.cpp
  text_file.cpp
)
dmls_public_headers(dmls_csv ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dmls_csv PRIVATE fmt::fmt dmls_warnings)
