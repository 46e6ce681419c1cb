#pragma once
// A test with a fresh scratch directory of its own, named after its suite and test, for the
// files it writes and the commands it runs.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "test_paths.h"

namespace dof::test {

class ScratchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = scratchDir(std::string(info->test_suite_name()) + "-" + info->name());
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  // Writes `text` to the file `name` in the directory; returns its path.
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  std::string dir_;
};

}  // namespace dof::test
