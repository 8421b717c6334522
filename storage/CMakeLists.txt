# swingfree::storage — SQLite persistence of the maneuver cache and the job table.
find_package(SQLite3 REQUIRED)

add_library(swingfree_storage
  src/database.cpp
  src/schema.cpp
  src/connection_pool.cpp
  src/maneuver_store.cpp
  src/maneuver_merge.cpp
)
add_library(swingfree::storage ALIAS swingfree_storage)
target_include_directories(swingfree_storage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swingfree_storage PRIVATE SQLite::SQLite3)
