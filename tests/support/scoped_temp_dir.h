// A fresh empty directory for one test's files, removed with everything in it when the object
// goes out of scope, so that a test run leaves nothing behind in the temporary folder.
#ifndef SYMMAT_TESTS_SUPPORT_SCOPED_TEMP_DIR_H_
#define SYMMAT_TESTS_SUPPORT_SCOPED_TEMP_DIR_H_

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace symmat {
namespace testing {

class ScopedTempDir {
 public:
  // Under GoogleTest's temporary directory ($TEST_TMPDIR or /tmp), named symmat_<prefix>_XXXXXX.
  explicit ScopedTempDir(const std::string& prefix = "test") {
    std::string pattern = ::testing::TempDir() + "symmat_" + prefix + "_XXXXXX";
    if (mkdtemp(&pattern[0]) != nullptr) {
      path_ = pattern;
    } else {
      ADD_FAILURE() << "mkdtemp " << pattern;
    }
  }
  ~ScopedTempDir() {
    if (path_.empty()) return;
    std::error_code error;
    std::filesystem::remove_all(path_, error);
    if (error) ADD_FAILURE() << "cannot remove " << path_ << ": " << error.message();
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;

  const std::string& path() const { return path_; }
  // path() + "/" + name.
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace testing
}  // namespace symmat

#endif  // SYMMAT_TESTS_SUPPORT_SCOPED_TEMP_DIR_H_
