# parkbot_records: the SQLite trial store (one database file per station).
add_library(parkbot_records STATIC
  database.cpp
  field_library.cpp
  utc_time.cpp
  mcap_writer.cpp
  migrations.cpp
  record_writer.cpp
  sqlite_trial_reads.cpp
  sqlite_trial_store.cpp
  plan_records.cpp
  include/parkbot/records/plan_record.hpp
  trial_export.cpp
  trial_recorder.cpp
  include/parkbot/records/trial_recorder.hpp
  trial_rows.cpp
  table_iv.cpp
  mbtiles_reader.cpp
)
target_include_directories(parkbot_records PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(SQLite3 REQUIRED)
target_link_libraries(parkbot_records PUBLIC parkbot_core Qt6::Core PRIVATE SQLite::SQLite3)
parkbot_set_warnings(parkbot_records)

# MAVLink frames -> records rows, the link recorder, tlog import (links parkbot_comms).
add_subdirectory(mavlink)
