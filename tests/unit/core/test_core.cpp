// Core: atomic output never leaves partial files; summaries refuse NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/summary.hpp"

namespace fs = std::filesystem;

static fs::path scratch_dir(const std::string& name) {
  auto d = fs::temp_directory_path() / ("tbc_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(AtomicFile, FailedWriterLeavesNothing) {
  auto d = scratch_dir("atomic_fail");
  EXPECT_THROW(tbc::write_file_atomic(d / "out.txt",
                                      [](const fs::path& tmp) {
                                        std::ofstream(tmp) << "partial";
                                        throw tbc::IoError("disk full");
                                      }),
               tbc::IoError);
  EXPECT_TRUE(fs::is_empty(d));
  fs::remove_all(d);
}

TEST(AtomicFile, FailedWriterKeepsPreviousFile) {
  auto d = scratch_dir("atomic_keep");
  tbc::write_text_atomic(d / "out.txt", "complete");
  EXPECT_THROW(tbc::write_file_atomic(d / "out.txt",
                                      [](const fs::path& tmp) {
                                        std::ofstream(tmp) << "half";
                                        throw tbc::IoError("crash");
                                      }),
               tbc::IoError);
  std::ifstream f(d / "out.txt");
  std::string s;
  f >> s;
  EXPECT_EQ(s, "complete");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

TEST(AtomicFile, MissingDirectoryIsAnInputError) {
  try {
    tbc::check_output_path("/nonexistent_dir_xyz/out.h5", "-o");
    FAIL() << "no error";
  } catch (const tbc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("-o /nonexistent_dir_xyz/out.h5"), std::string::npos);
  }
}

TEST(Summary, RefusesNaNAndNamesTheKey) {
  auto d = scratch_dir("summary");
  nlohmann::json j = {{"ok", 1.0}, {"nested", {{"bad", std::nan("")}}}};
  try {
    tbc::write_summary(d / "s.json", j);
    FAIL() << "NaN accepted";
  } catch (const tbc::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("nested.bad"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(d / "s.json"));
  fs::remove_all(d);
}
