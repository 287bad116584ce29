# parkbot_records: the SQLite trial store (one database file per station).
add_library(parkbot_records STATIC
  database.cpp
  migrations.cpp
  trial_rows.cpp
)
target_include_directories(parkbot_records PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(SQLite3 REQUIRED)
target_link_libraries(parkbot_records PUBLIC parkbot_core PRIVATE SQLite::SQLite3)
parkbot_set_warnings(parkbot_records)
