#include "symmat/fem/blas_threads.h"

#include <dlfcn.h>

#include <string>

#include <gtest/gtest.h>

namespace symmat {
namespace {

// scripts/install_dependencies.sh installs OpenBLAS and makes it the system BLAS; the link
// order of third_party/dependencies.cmake must make CHOLMOD's dgemm_ come from it, not from the
// ATLAS libf77blas that libceres brings along (2x slower here, BUILD_NOTES.md "BLAS").
TEST(BlasThreadsTest, TheProcessBlasIsOpenBlasAndTakesAThreadCount) {
  EXPECT_TRUE(SetBlasThreads(2));
  EXPECT_EQ(BlasThreads(), 2);
  EXPECT_TRUE(SetBlasThreads(1));
  EXPECT_EQ(BlasThreads(), 1);
  void* dgemm = dlsym(RTLD_DEFAULT, "dgemm_");
  ASSERT_NE(dgemm, nullptr);
  Dl_info info;
  ASSERT_NE(dladdr(dgemm, &info), 0);
  const std::string library = info.dli_fname;
  EXPECT_EQ(library.find("atlas"), std::string::npos) << library;
  EXPECT_EQ(library.find("f77blas"), std::string::npos) << library;
}

TEST(BlasThreadsDeathTest, AThreadCountBelowOneIsAProgrammerError) {
  EXPECT_DEATH(SetBlasThreads(0), "num_threads");
}

}  // namespace
}  // namespace symmat
