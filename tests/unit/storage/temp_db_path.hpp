// A fresh database file name in the system temp directory, removed (with its WAL files) at scope
// end.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace swingfree::storage {

class TempDbPath {
 public:
  TempDbPath() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (std::string("swingfree_storage_") + info->test_suite_name() + "_" + info->name() +
             ".db");
    remove_all();
  }
  ~TempDbPath() { remove_all(); }
  std::string str() const { return path_.string(); }

 private:
  void remove_all() {
    for (const char* suffix : {"", "-wal", "-shm"}) {
      std::filesystem::remove(path_.string() + suffix);
    }
  }
  std::filesystem::path path_;
};

}  // namespace swingfree::storage
